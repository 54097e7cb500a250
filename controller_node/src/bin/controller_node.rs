//! `controller_node`: see [`controller_node::controller`].

fn main() -> std::process::ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    controller_node::exit("controller_node", controller_node::controller::main(&argv))
}
