//! `cobweb`: inspect, validate and convert Caligari trueSpace files from the command line.
//!
//! Exit codes: 0 when every input was good, 1 when some input was bad (each named on stderr as
//! `error: FILE: chunk TYPE id N at byte OFFSET: WHAT`), 2 for usage errors (clap's own code).

mod alloc;

#[global_allocator]
static ALLOCATOR: alloc::WriteFirst = alloc::WriteFirst;
mod args;
mod batch;
mod convert;
mod files;
mod folders;
mod info;
mod report;
mod validate;

use clap::{CommandFactory, Parser};

use args::{Cli, Command, ConvertArgs, SynthArgs};
use convert::Format;
use files::STDIO;
use report::{guarded, Failure, Reporter};

fn usage_error(message: String) -> ! {
    let mut command = Cli::command();
    let convert = command.find_subcommand_mut("convert").cloned().unwrap_or(command);
    convert.bin_name("cobweb convert").error(clap::error::ErrorKind::ArgumentConflict, message).exit()
}

fn run_convert(args: &ConvertArgs, reporter: Reporter) -> bool {
    if let Some(out_dir) = &args.out_dir {
        let Some(target) = args.to else {
            usage_error("--out-dir needs --to glb|gltf|ascii|binary|obj|stl".into());
        };
        if args.paths.iter().any(|p| p == STDIO) {
            usage_error("batch conversion reads files and folders, not standard input".into());
        }
        return batch::run(&args.paths, out_dir, Format::from_target(target, args.flavour), reporter);
    }
    let (input, output) = match (args.paths.as_slice(), args.to) {
        ([input, output], _) => (input, output.clone()),
        // `convert --to glb model.cob`: model.glb beside it, named as a batch names its outputs.
        ([input], Some(target)) if input != STDIO => {
            let path = std::path::Path::new(input);
            let folder = path.parent().unwrap_or(std::path::Path::new(""));
            (input, batch::output_path(folder, None, path, Format::from_target(target, args.flavour)).display().to_string())
        }
        _ => usage_error(format!(
            "convert takes INPUT OUTPUT, INPUT with --to (the output beside it), or --out-dir DIR for many inputs; got {} paths",
            args.paths.len()
        )),
    };
    let output = &output;
    let format = match args.to {
        Some(target) => Format::from_target(target, args.flavour),
        None if output == STDIO => usage_error("writing to standard output needs --to glb|gltf|ascii|binary|obj|stl".into()),
        None => match Format::from_extension(output, args.flavour) {
            Some(format) => format,
            None => usage_error(format!(
                "cannot tell the format of {output} from its extension (.glb, .gltf, .cob, .scn, .obj, .stl); use --to"
            )),
        },
    };
    if format == Format::Obj && output == STDIO {
        usage_error("an OBJ comes with its .mtl and textures: write it to a file, not to standard output".into());
    }
    convert::run_single(input, output, format, reporter)
}

fn run_synth(args: &SynthArgs, reporter: Reporter) -> bool {
    let result = guarded(|| {
        let file = cobweb_scenes::synth::uv_sphere(args.segments, args.rings);
        let written = cobweb_codec::write(&file, args.flavour.flavour()).map_err(Failure::Convert)?;
        reporter.warnings(&args.output, &written.warnings);
        files::write_output(&args.output, &written.bytes)
    });
    match result {
        Ok(()) => true,
        Err(failure) => {
            reporter.error(&args.output, &failure);
            false
        }
    }
}

fn main() {
    alloc::tune();
    let cli = Cli::parse();
    let reporter = Reporter { quiet: cli.quiet, all_warnings: cli.all_warnings };
    let ok = match &cli.command {
        Command::Info(args) => {
            let (files, listed) = folders::expand(&args.files, reporter);
            info::run(&files, args.json, reporter) && listed
        }
        Command::Convert(args) => run_convert(args, reporter),
        Command::Validate(args) => {
            let (files, listed) = folders::expand(&args.files, reporter);
            validate::run(&files, reporter) && listed
        }
        Command::SynthSphere(args) => run_synth(args, reporter),
    };
    std::process::exit(if ok { 0 } else { 1 });
}
