fn main() {
    eprintln!("not yet: the FMU packager is being written");
}
