fn main() {
    eprintln!("not yet: the scenario runner is being written");
}
