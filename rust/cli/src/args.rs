//! The command line as clap sees it. Checks clap cannot express (two positionals unless
//! `--out-dir`, `--to` when writing to stdout) live in `main.rs` and end as usage errors too.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

#[derive(Parser, Debug)]
#[command(
    name = "cobweb",
    version,
    about = "Inspect, validate and convert Caligari trueSpace files (.cob, .scn)",
    after_help = "Exit codes: 0 all good, 1 some input was bad, 2 usage error.",
    arg_required_else_help = true
)]
pub struct Cli {
    /// Print only errors: no warnings, no progress, no summaries
    #[arg(long, short, global = true)]
    pub quiet: bool,

    /// Print every warning (by default the first 10 of each kind per file, then how many more)
    #[arg(long, global = true)]
    pub all_warnings: bool,

    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Show each file's chunk tree (type, version, id, parent, offset, size, name) and warnings
    Info(InfoArgs),
    /// Convert one file (INPUT OUTPUT), or many with --out-dir
    Convert(ConvertArgs),
    /// Check structure: parents exist, indices in range, materials defined, counts
    Validate(ValidateArgs),
    /// Write the benchmark UV sphere with the project's own writer
    #[command(hide = true)]
    SynthSphere(SynthArgs),
}

#[derive(Args, Debug)]
pub struct InfoArgs {
    /// Files to describe, and folders, searched recursively for .cob and .scn files (`-` reads standard input)
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<String>,

    /// One JSON document per file, one per line
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
#[command(after_help = "\
Single file:  cobweb convert INPUT OUTPUT [--flavour ascii|binary]
              cobweb convert --to FORMAT INPUT   (the output beside INPUT: model.glb)
              The format follows OUTPUT's extension (.glb, .gltf, .cob, .scn, .obj, .stl)
              unless --to is given. `-` is standard input or output; writing to `-` needs --to.
              An .obj comes with its .mtl and the textures it names, written beside it.
              A .glb, .gltf or .obj INPUT becomes a trueSpace file (binary unless
              --flavour ascii); the files it refers to are looked up beside it, and its
              textures are written beside the output.
Batch:        cobweb convert --to glb|gltf|ascii|binary|obj|stl --out-dir DIR INPUT...
              Folders are searched recursively for .cob and .scn files (not DIR itself,
              when it lies inside one); output files keep their path relative to the
              folder given (a second input of one path, or of one path but for case, or
              an output that is another input, gets a numbered name, NAME~2.glb, and a
              warning). Files are converted in parallel; a failing file does not stop
              the others, and makes the exit code 1.
Textures are looked up beside each input file.")]
pub struct ConvertArgs {
    /// INPUT OUTPUT, or with --out-dir any number of INPUT files and folders
    #[arg(required = true, value_name = "PATH")]
    pub paths: Vec<String>,

    /// Output format (required with --out-dir and when OUTPUT is `-`)
    #[arg(long, value_enum)]
    pub to: Option<Target>,

    /// Convert every INPUT into this folder (batch mode)
    #[arg(long, value_name = "DIR")]
    pub out_dir: Option<PathBuf>,

    /// Flavour of a .cob/.scn output (default: the input's)
    #[arg(long, value_enum)]
    pub flavour: Option<FlavourArg>,
}

#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// Files to check, and folders, searched recursively for .cob and .scn files (`-` reads standard input)
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<String>,
}

#[derive(Args, Debug)]
pub struct SynthArgs {
    #[arg(long, default_value_t = 700)]
    pub segments: u32,
    #[arg(long, default_value_t = 700)]
    pub rings: u32,
    #[arg(long, value_enum, default_value = "binary")]
    pub flavour: FlavourArg,
    /// Where to write the file (`-` for standard output)
    pub output: String,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Glb,
    Gltf,
    Ascii,
    Binary,
    /// Wavefront OBJ, with its .mtl and textures written beside it
    Obj,
    /// Binary STL: one solid, world space, Z up, numbers as stored
    Stl,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlavourArg {
    Ascii,
    Binary,
}

impl FlavourArg {
    pub fn flavour(self) -> cobweb_codec::Flavour {
        match self {
            FlavourArg::Ascii => cobweb_codec::Flavour::Ascii,
            FlavourArg::Binary => cobweb_codec::Flavour::Binary,
        }
    }
}
