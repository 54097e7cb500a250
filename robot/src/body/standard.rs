//! Standard bodies: the Revolve2 v1 robots shipped in `params/bodies/`, and snakes of any length.

use super::module::ModuleKind;
use super::spec::ModuleSpec;
use super::tree::Body;

/// The 22 standard robots of Revolve2 v1 (`params/bodies/`, from `revolve2-standards`): each
/// name with its body-file text, by name.
pub const STANDARD: [(&str, &str); 22] = [
    ("ant", include_str!("../../../params/bodies/ant.yaml")),
    ("babya", include_str!("../../../params/bodies/babya.yaml")),
    ("babyb", include_str!("../../../params/bodies/babyb.yaml")),
    ("blokky", include_str!("../../../params/bodies/blokky.yaml")),
    ("garrix", include_str!("../../../params/bodies/garrix.yaml")),
    ("gecko", include_str!("../../../params/bodies/gecko.yaml")),
    ("insect", include_str!("../../../params/bodies/insect.yaml")),
    ("linkin", include_str!("../../../params/bodies/linkin.yaml")),
    ("longleg", include_str!("../../../params/bodies/longleg.yaml")),
    ("park", include_str!("../../../params/bodies/park.yaml")),
    ("penguin", include_str!("../../../params/bodies/penguin.yaml")),
    ("pentapod", include_str!("../../../params/bodies/pentapod.yaml")),
    ("queen", include_str!("../../../params/bodies/queen.yaml")),
    (
        "salamander",
        include_str!("../../../params/bodies/salamander.yaml"),
    ),
    ("snake", include_str!("../../../params/bodies/snake.yaml")),
    ("spider", include_str!("../../../params/bodies/spider.yaml")),
    ("squarish", include_str!("../../../params/bodies/squarish.yaml")),
    ("stingray", include_str!("../../../params/bodies/stingray.yaml")),
    ("tinlicker", include_str!("../../../params/bodies/tinlicker.yaml")),
    ("turtle", include_str!("../../../params/bodies/turtle.yaml")),
    ("ww", include_str!("../../../params/bodies/ww.yaml")),
    ("zappa", include_str!("../../../params/bodies/zappa.yaml")),
];

/// The standard robot `name` ([`STANDARD`]); `None` for a name not among them.
pub fn named(name: &str) -> Option<Body> {
    let (_, text) = STANDARD.iter().find(|(n, _)| *n == name)?;
    Some(Body::from_yaml(text).expect("the shipped standard robots are valid"))
}

/// The Revolve2 v1 gecko (6 hinges, 6 bricks).
pub fn gecko() -> Body {
    named("gecko").expect("the gecko is a standard robot")
}

/// A chain of `hinges` hinges off the core's front, each followed by a brick, the hinge axes
/// alternating between vertical and horizontal (Revolve2's snake pattern).
pub fn snake(hinges: usize) -> Body {
    let mut spec: Option<Box<ModuleSpec>> = None;
    for i in (0..hinges).rev() {
        let mut brick = ModuleSpec::new(ModuleKind::Brick);
        brick.front = spec;
        brick.rotation = if i % 2 == 1 { 3 } else { 0 };
        let mut hinge = ModuleSpec::new(ModuleKind::Hinge);
        hinge.rotation = (i % 2) as i64;
        hinge.attachment = Some(Box::new(brick));
        spec = Some(Box::new(hinge));
    }
    let mut core = ModuleSpec::new(ModuleKind::Core);
    core.front = spec;
    Body::from_spec(&core).expect("a straight chain never overlaps")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standard_robots_are_the_body_files_by_name() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../params/bodies");
        let mut files: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| {
                e.unwrap()
                    .file_name()
                    .to_string_lossy()
                    .trim_end_matches(".yaml")
                    .to_string()
            })
            .collect();
        files.sort();
        let names: Vec<&str> = STANDARD.iter().map(|(n, _)| *n).collect();
        assert_eq!(names, files);
        for (name, _) in STANDARD {
            let text = std::fs::read_to_string(dir.join(format!("{name}.yaml"))).unwrap();
            assert_eq!(named(name), Some(Body::from_yaml(&text).unwrap()), "{name}");
        }
        assert_eq!(gecko().hinge_count(), 6);
        assert_eq!(named("gecko2"), None);
    }
}
