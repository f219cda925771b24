//! as2c: an ActionScript 2 compiler with MTASC's command line.
//!
//! The pipeline, one module a phase, data flowing one way:
//!
//! ```text
//! AS2 text --lexer--> tokens --parser--> syntax tree (ast)
//!          --typer--> typed tree (tast) --codegen--> AVM1 actions
//!          --swfgen--> SWF tags --> bytes
//! ```

pub mod error;
pub mod lexer;
pub mod ast;
pub mod parser;
pub mod classpath;
pub mod typer;
pub mod tast;
pub mod codegen;
pub mod swfgen;
pub mod options;
