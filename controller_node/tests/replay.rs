//! Offline replay: the committed sample bag's target observations, fed to the controller logic
//! without DDS, give exactly the commands recorded in the bag (a regression test of the
//! controller's behaviour; the bag is bags/samples/chase_10s, recorded with
//! `demo --seconds 10 --record bags/samples/chase_10s`).

use controller_node::logic::Logic;
use msgs::{ControllerState, TargetObservation, decode};
use robot::artifact::Artifact;
use std::path::PathBuf;

#[test]
fn replaying_the_sample_bag_gives_the_recorded_commands() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let artifact = Artifact::load(&root.join("params/robots/quick.yaml")).unwrap();
    let messages = bags::read_messages(&root.join("bags/samples/chase_10s")).unwrap();
    let observations: Vec<TargetObservation> = messages
        .iter()
        .filter(|m| m.topic == "/target")
        .map(|m| decode(&m.data).unwrap())
        .collect();
    let states: Vec<ControllerState> = messages
        .iter()
        .filter(|m| m.topic == "/controller_state")
        .map(|m| decode(&m.data).unwrap())
        .collect();
    assert_eq!(observations.len(), 600);
    assert_eq!(states.len(), 600);
    let mut logic = Logic::new(&artifact, 0.5).unwrap();
    let mut brains = std::collections::BTreeSet::new();
    for (obs, recorded) in observations.into_iter().zip(&states) {
        assert_eq!(obs.header.stamp, recorded.header.stamp);
        let t = obs.header.stamp.secs_f64();
        logic.observe(obs, t);
        let step = logic.step(t, 1.0 / 60.0);
        assert_eq!(step.commands, recorded.commands, "commands at t = {t} s");
        assert_eq!(step.state, recorded.state, "state at t = {t} s");
        brains.insert(step.state);
    }
    assert!(
        brains.contains("rotate") && brains.contains("follow"),
        "{brains:?}"
    );
}
