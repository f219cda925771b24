//! `fla2swf <file.toml> -o <out.swf> [--manifest <out.json>] [--compress]`
//!
//! Outputs are written to a temporary file beside the target and renamed into
//! place, so a failed build never leaves a half-written or stale-looking file.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fla2swf::{build, BuildOptions};

const USAGE: &str = "usage: fla2swf <file.toml> -o <out.swf> [--manifest <out.json>] [--compress]";

#[derive(Debug, PartialEq)]
struct Arguments {
    input: PathBuf,
    output: PathBuf,
    manifest: Option<PathBuf>,
    compress: bool,
}

fn parse_arguments(arguments: &[String]) -> Result<Arguments, String> {
    let mut input = None;
    let mut output = None;
    let mut manifest = None;
    let mut compress = false;
    let mut rest = arguments.iter();
    while let Some(argument) = rest.next() {
        match argument.as_str() {
            "-o" => output = Some(value_of(&mut rest, "-o")?),
            "--manifest" => manifest = Some(value_of(&mut rest, "--manifest")?),
            "--compress" => compress = true,
            flag if flag.starts_with('-') => return Err(format!("unknown option {flag}")),
            file if input.is_none() => input = Some(PathBuf::from(file)),
            extra => return Err(format!("unexpected argument {extra}")),
        }
    }
    Ok(Arguments {
        input: input.ok_or("missing the stage file")?,
        output: output.ok_or("missing -o <out.swf>")?,
        manifest,
        compress,
    })
}

fn value_of<'a>(
    rest: &mut impl Iterator<Item = &'a String>,
    option: &str,
) -> Result<PathBuf, String> {
    rest.next()
        .map(PathBuf::from)
        .ok_or_else(|| format!("{option} needs a file name"))
}

/// Writes through a temporary sibling file and a rename, so readers see
/// either the old file or the complete new one.
fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let file_name = path
        .file_name()
        .map(|name| name.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temporary = path.with_file_name(format!(".{file_name}.{}.tmp", std::process::id()));
    let result = fs::File::create(&temporary)
        .and_then(|mut file| file.write_all(bytes).and_then(|()| file.sync_all()))
        .and_then(|()| fs::rename(&temporary, path));
    if result.is_err() {
        let _ = fs::remove_file(&temporary);
    }
    result
}

fn run(arguments: Arguments) -> Result<(), String> {
    let file = arguments.input.to_string_lossy().into_owned();
    let text = fs::read_to_string(&arguments.input)
        .map_err(|error| format!("{file}: cannot read: {error}"))?;
    let built = build(
        &file,
        &text,
        BuildOptions {
            compress: arguments.compress,
        },
    )
    .map_err(|error| error.to_string())?;
    let write = |path: &Path, bytes: &[u8]| {
        write_atomically(path, bytes)
            .map_err(|error| format!("{}: cannot write: {error}", path.display()))
    };
    write(&arguments.output, &built.swf)?;
    if let Some(manifest) = &arguments.manifest {
        write(manifest, built.manifest.as_bytes())?;
    }
    Ok(())
}

fn main() -> ExitCode {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    if arguments
        .iter()
        .any(|argument| argument == "-h" || argument == "--help")
    {
        println!("{USAGE}");
        return ExitCode::SUCCESS;
    }
    let arguments = match parse_arguments(&arguments) {
        Ok(arguments) => arguments,
        Err(message) => {
            eprintln!("fla2swf: {message}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(arguments) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(arguments: &[&str]) -> Vec<String> {
        arguments
            .iter()
            .map(|argument| argument.to_string())
            .collect()
    }

    #[test]
    fn reads_input_output_manifest_and_compress() {
        let parsed = parse_arguments(&strings(&[
            "a.toml",
            "-o",
            "a.swf",
            "--manifest",
            "a.json",
            "--compress",
        ]))
        .unwrap();
        assert_eq!(
            parsed,
            Arguments {
                input: "a.toml".into(),
                output: "a.swf".into(),
                manifest: Some("a.json".into()),
                compress: true
            }
        );
    }

    #[test]
    fn output_is_required() {
        assert_eq!(
            parse_arguments(&strings(&["a.toml"])),
            Err("missing -o <out.swf>".to_string())
        );
    }

    #[test]
    fn unknown_options_and_extra_files_are_refused() {
        assert_eq!(
            parse_arguments(&strings(&["a.toml", "-x"])),
            Err("unknown option -x".to_string())
        );
        assert_eq!(
            parse_arguments(&strings(&["a.toml", "b.toml", "-o", "a.swf"])),
            Err("unexpected argument b.toml".to_string())
        );
        assert_eq!(
            parse_arguments(&strings(&["a.toml", "-o"])),
            Err("-o needs a file name".to_string())
        );
    }
}
