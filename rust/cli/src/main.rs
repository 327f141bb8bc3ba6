fn main() {
    eprintln!("cobweb: not written yet");
    std::process::exit(2);
}
