"""The controller node's CPU and wake-ups per thread with no peer at all: what it costs to be
alive (issue 47: where the time goes). Starts `target/release/controller_node` on the quick
robot with the node arguments given, waits 3 s, then counts 10 s from /proc/PID/task/*/stat
(utime + stime) and status (voluntary + involuntary context switches).

    ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_DOMAIN_ID=77 python3 tools/node_threads.py -p lockstep:=true
    ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ROS_DOMAIN_ID=77 python3 tools/node_threads.py   # 60 Hz wall time

Use a domain no other DDS program on the machine is on; the node stays on loopback.
"""
import os, sys, time, subprocess
def snap(pid):
    out = {}
    for tid in os.listdir(f'/proc/{pid}/task'):
        try:
            st = open(f'/proc/{pid}/task/{tid}/stat').read(); ss = open(f'/proc/{pid}/task/{tid}/status').read()
        except OSError: continue
        name = st[st.index('(')+1:st.rindex(')')]; f = st[st.rindex(')')+2:].split()
        cpu = (int(f[11]) + int(f[12])) / 100.0
        sw = sum(int(l.split()[1]) for l in ss.splitlines() if 'ctxt_switches' in l)
        a = out.setdefault(name, [0.0, 0]); a[0] += cpu; a[1] += sw
    return out
args = sys.argv[1:]
p = subprocess.Popen(['target/release/controller_node', '--ros-args', '-p', 'artifact:=params/robots/quick.yaml', '-p', 'peer_timeout:=0'] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(3); a = snap(p.pid); time.sleep(10); b = snap(p.pid)
p.send_signal(2); p.wait()
tot = [0, 0]
for n in b:
    c = (b[n][0] - a.get(n, [0, 0])[0]) * 100; w = (b[n][1] - a.get(n, [0, 0])[1]) / 10
    tot[0] += c; tot[1] += w
    print(f'  {n:<16} {c:6.1f} ms CPU/s {w:7.1f} wake-ups/s')
print(f'  all              {tot[0]:6.1f} ms CPU/s {tot[1]:7.1f} wake-ups/s')
