//! Writes the fuzzer's seed inputs, `DIR/TARGET/NAME` for every target (`tools/fuzz.sh`).

fn main() {
    let dir = std::env::args().nth(1).expect("usage: fuzz_seeds DIR");
    for target in fuzzing::Target::ALL {
        let d = std::path::Path::new(&dir).join(target.name());
        std::fs::create_dir_all(&d).expect("the corpus directory is writable");
        for (name, data) in fuzzing::seeds(target) {
            std::fs::write(d.join(name), data).expect("the corpus directory is writable");
        }
    }
}
