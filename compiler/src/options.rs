//! MTASC's command line: single-dash long options, parsed by hand.

use std::fmt;
use std::path::PathBuf;

use crate::swfgen::HeaderSpec;

/// What `-trace` asked for.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub enum TraceMode {
    /// `trace(x)` compiles to the Trace action.
    #[default]
    Action,
    /// `-trace no`: traces are removed.
    Removed,
    /// `-trace pkg.fn`: `fn(msg, "Class::method", "file", line)`.
    Function(String),
}

#[derive(Clone, Debug, PartialEq, Default)]
pub struct Options {
    /// `-cp` arguments as given (each may hold `;`-separated directories), in order.
    pub class_paths: Vec<String>,
    /// Class files named on the command line, as given (`Ch14_01.as`, `a/b/C.as`).
    pub files: Vec<String>,
    /// `-pack` package paths (`a/b`).
    pub packs: Vec<String>,
    /// `-timeline [N:]FILE.as`: frame scripts of the main timeline, in order.
    pub timelines: Vec<crate::timeline::TimelineArg>,
    pub swf: Option<PathBuf>,
    pub out: Option<PathBuf>,
    pub header: Option<HeaderSpec>,
    pub main: bool,
    pub version: Option<u8>,
    pub strict: bool,
    pub infer: bool,
    pub trace: TraceMode,
    pub keep: bool,
    pub frame: u16,
    pub group: bool,
    /// `-exclude` arguments: a file listing classes, or `;`-separated class names.
    pub excludes: Vec<String>,
    pub verbose: bool,
    pub msvc: bool,
    pub wimp: bool,
    /// `-mx`: the mx components are precompiled (typed for signatures only, not generated).
    pub mx: bool,
    pub help: bool,
}

/// A command line that cannot be run; `main` prints it with the usage and exits 2.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UsageError(pub String);

impl fmt::Display for UsageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// Each option with its argument's name and its help, as MTASC lists them.
const OPTION_HELP: &[(&str, &str, &str)] = &[
    ("-pack", "<path>", "compile all files in target package"),
    ("-cp", "<paths>", "add classpath"),
    ("-v", "", "turn on verbose mode"),
    ("-strict", "", "turn on strict mode"),
    ("-infer", "", "turn on local variables inference"),
    ("-wimp", "", "turn on warnings for unused imports"),
    ("-msvc", "", "use MSVC style errors"),
    ("-mx", "", "use precompiled mx package"),
    ("-swf", "<file>", "swf file to update"),
    ("-out", "<file>", "swf output file"),
    ("-keep", "", "does not remove AS2 classes from input SWF"),
    ("-frame", "<frame>", "export into target frame (must exist in the swf)"),
    ("-main", "", "enable main entry point"),
    ("-timeline", "[<frame>:]<file>", "compile a file's statements as the actions of a frame (default 1) of the main timeline"),
    ("-header", "<header>", "specify header format 'width:height:fps[:RRGGBB]'"),
    ("-group", "", "group classes into a single clip"),
    ("-exclude", "<file>", "exclude classes listed in file"),
    ("-version", "<n>", "change SWF version (6,7,8,...)"),
    ("-trace", "<function>", "specify a TRACE function ('no' removes traces)"),
    ("-help", "", "display this list of options"),
];

pub fn usage() -> String {
    let mut text = String::from("as2c: ActionScript 2 compiler (MTASC 1.14 command line)\n Usage : as2c [options] <files...>\n Options :\n");
    for (name, arg, help) in OPTION_HELP {
        let head = if arg.is_empty() { name.to_string() } else { format!("{name} {arg}") };
        text.push_str(&format!("  {head} : {help}\n"));
    }
    text
}

impl Options {
    /// Parses the arguments after the program name.
    pub fn parse(args: &[String]) -> Result<Options, UsageError> {
        let mut options = Options { frame: 1, ..Options::default() };
        let mut rest = args.iter();
        while let Some(arg) = rest.next() {
            let mut value = |name: &str| {
                rest.next().cloned().ok_or_else(|| UsageError(format!("option {name} needs an argument")))
            };
            match arg.as_str() {
                "-cp" => options.class_paths.push(value(arg)?),
                "-pack" => options.packs.push(value(arg)?),
                "-timeline" => options.timelines.push(crate::timeline::TimelineArg::parse(&value(arg)?)),
                "-swf" => options.swf = Some(PathBuf::from(value(arg)?)),
                "-out" => options.out = Some(PathBuf::from(value(arg)?)),
                "-header" => {
                    let text = value(arg)?;
                    options.header = Some(HeaderSpec::parse(&text).ok_or_else(|| UsageError(format!("Invalid header format: {text}")))?);
                }
                "-version" => options.version = Some(parse_version(&value(arg)?)?),
                "-frame" => options.frame = parse_frame(&value(arg)?)?,
                "-trace" => options.trace = parse_trace(&value(arg)?),
                "-exclude" => options.excludes.push(value(arg)?),
                "-main" => options.main = true,
                "-strict" => options.strict = true,
                "-infer" => options.infer = true,
                "-keep" => options.keep = true,
                "-group" => options.group = true,
                "-v" => options.verbose = true,
                "-msvc" => options.msvc = true,
                "-wimp" => options.wimp = true,
                "-mx" => options.mx = true,
                "-help" | "--help" => options.help = true,
                other if other.starts_with('-') && other.len() > 1 => {
                    return Err(UsageError(format!("unknown option {other}")));
                }
                file => options.files.push(file.to_string()),
            }
        }
        options.check()?;
        Ok(options)
    }

    /// Combinations MTASC refuses.
    fn check(&self) -> Result<(), UsageError> {
        if self.keep && self.header.is_some() {
            return Err(UsageError("-keep cannot be used together with -header".into()));
        }
        Ok(())
    }

    /// Where the SWF is written: `-out`, else the `-swf` file itself.
    pub fn output_path(&self) -> Option<&PathBuf> {
        self.out.as_ref().or(self.swf.as_ref())
    }
}

fn parse_version(text: &str) -> Result<u8, UsageError> {
    match text.parse::<u8>() {
        Ok(v) if (6..=10).contains(&v) => Ok(v),
        _ => Err(UsageError(format!("Invalid SWF version: {text} (6 to 10)"))),
    }
}

fn parse_frame(text: &str) -> Result<u16, UsageError> {
    match text.parse::<u16>() {
        Ok(n) if n > 0 => Ok(n),
        _ => Err(UsageError(format!("Invalid frame: {text}"))),
    }
}

fn parse_trace(text: &str) -> TraceMode {
    match text {
        "no" | "" => TraceMode::Removed,
        function => TraceMode::Function(function.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(line: &str) -> Result<Options, UsageError> {
        let args: Vec<String> = line.split_whitespace().map(str::to_string).collect();
        Options::parse(&args)
    }

    #[test]
    fn the_project_build_line_parses() {
        let o = parse("-swf build/stage/ch14_01.swf -out swf/ch14_01.swf -main -version 8 -header 550:400:24 -cp as2 Ch14_01.as").unwrap();
        assert_eq!(o.swf, Some(PathBuf::from("build/stage/ch14_01.swf")));
        assert_eq!(o.output_path(), Some(&PathBuf::from("swf/ch14_01.swf")));
        assert!(o.main);
        assert_eq!(o.version, Some(8));
        assert_eq!(o.header, Some(HeaderSpec { width: 550, height: 400, fps: 24.0, background: None }));
        assert_eq!(o.class_paths, ["as2"]);
        assert_eq!(o.files, ["Ch14_01.as"]);
        assert_eq!(o.frame, 1);
    }

    #[test]
    fn class_paths_repeat() {
        let o = parse("-cp a;b -cp c X.as").unwrap();
        assert_eq!(o.class_paths, ["a;b", "c"]);
    }

    #[test]
    fn trace_modes() {
        assert_eq!(parse("-trace no A.as").unwrap().trace, TraceMode::Removed);
        assert_eq!(parse("-trace my.Log.trace A.as").unwrap().trace, TraceMode::Function("my.Log.trace".into()));
        assert_eq!(parse("A.as").unwrap().trace, TraceMode::Action);
    }

    #[test]
    fn bad_usage_is_reported() {
        assert!(parse("-frame 0 A.as").is_err());
        assert!(parse("-frame x A.as").is_err());
        assert!(parse("-header 1:2 A.as").is_err());
        assert!(parse("-version seven A.as").is_err());
        assert!(parse("-bogus A.as").is_err());
        assert!(parse("A.as -swf").is_err());
        assert_eq!(
            parse("-keep -header 1:2:3 -swf a.swf A.as").unwrap_err().0,
            "-keep cannot be used together with -header"
        );
    }

    #[test]
    fn flags_are_recognised() {
        let o = parse("-strict -infer -keep -group -v -msvc -wimp -help -pack a/b -exclude ex.txt").unwrap();
        assert!(o.strict && o.infer && o.keep && o.group && o.verbose && o.msvc && o.wimp && o.help);
        assert_eq!(o.packs, ["a/b"]);
        assert_eq!(o.excludes, ["ex.txt"]);
    }

    #[test]
    fn usage_lists_every_option() {
        let text = usage();
        for (name, _, _) in OPTION_HELP {
            assert!(text.contains(name));
        }
    }

    #[test]
    fn mx_asks_for_precompiled_components() {
        assert!(parse("-mx App.as").unwrap().mx);
        assert!(!parse("App.as").unwrap().mx);
        assert!(usage().contains("-mx"));
    }
}
