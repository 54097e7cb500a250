"""Reads a rosbag2 MCAP bag with two third-party readers and checks it: rosbags (AnyReader,
which also checks type hashes) and mcap + mcap-ros2-support. Every message must decode and
the counts must match metadata.yaml. Prints a JSON summary; exit status 0 when all is well.

    pip install rosbags==0.11.9 mcap==1.6.0 mcap-ros2-support==0.6.0 pyyaml
    python3 tools/check_bag.py BAG_DIR
"""
import json
import sys
from collections import Counter
from pathlib import Path

import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

bag = Path(sys.argv[1])
meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
want = {t['topic_metadata']['name']: t['message_count'] for t in meta['topics_with_message_count']}
problems = []

# rosbags: types from the bag's own schemas, so the project's messages decode too.
rosbags_counts = Counter()
with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
    for conn, _t, raw in reader.messages():
        reader.deserialize(raw, conn.msgtype)
        rosbags_counts[conn.topic] += 1

mcap_counts = Counter()
for f in meta['relative_file_paths']:
    with open(bag / f, 'rb') as fh:
        r = make_reader(fh, decoder_factories=[DecoderFactory()])
        header = r.get_header()
        if header.profile != 'ros2':
            problems.append(f'profile {header.profile!r}')
        stats = r.get_summary().statistics
        for _schema, channel, _message, _decoded in r.iter_decoded_messages():
            mcap_counts[channel.topic] += 1
        if stats.message_count != meta['message_count']:
            problems.append(f'statistics say {stats.message_count} messages, metadata {meta["message_count"]}')

for name, n in want.items():
    if rosbags_counts[name] != n:
        problems.append(f'rosbags read {rosbags_counts[name]} of {n} messages on {name}')
    if mcap_counts[name] != n:
        problems.append(f'mcap-ros2 decoded {mcap_counts[name]} of {n} messages on {name}')
print(json.dumps({'topics': want, 'rosbags': dict(rosbags_counts), 'mcap_ros2': dict(mcap_counts), 'problems': problems}))
sys.exit(1 if problems else 0)
