//! `sim_robot`: see [`controller_node::sim`].

fn main() -> std::process::ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    controller_node::exit("sim_robot", controller_node::sim::main(&argv))
}
