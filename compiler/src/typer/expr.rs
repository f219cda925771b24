//! Typing expressions (MTASC's `type_val`), recording what each name refers to.

use super::types::{ClassId, Ty};
use super::{Typer, R};
use crate::ast::{BinaryOp, Expr, ExprKind, Function, NodeId, TypePath, UnaryOp};
use crate::error::Pos;
use crate::tast::{Binding, Builtin};

impl<'a> Typer<'a> {
    /// Types an expression whose value is used.
    pub(super) fn type_val(&mut self, e: &Expr) -> R<Ty> {
        self.type_expr(e, false)
    }

    /// `in_field`: `e` is the object of a field access, so an unresolved dotted name may
    /// still become a class path (`flash` in `flash.geom.Point`).
    fn type_expr(&mut self, e: &Expr, in_field: bool) -> R<Ty> {
        match &e.kind {
            ExprKind::Ident(name) => self.note_written(name),
            ExprKind::This => self.scope_mut().facts.this = true,
            ExprKind::Super => self.scope_mut().facts.super_ = true,
            _ => {}
        }
        self.type_expr_kind(e, in_field)
    }

    /// A name written in a nested function is looked up by name from the functions around
    /// it (MTASC's `used_in_block`, by the name as written whatever it means): a local of
    /// theirs of that name is kept in a variable.
    fn note_written(&mut self, name: &str) {
        let enclosing = self.scopes.len().saturating_sub(1);
        for outer in &mut self.scopes[..enclosing] {
            outer.facts.by_name.insert(name.to_string());
        }
    }

    fn type_expr_kind(&mut self, e: &Expr, in_field: bool) -> R<Ty> {
        match &e.kind {
            ExprKind::Int(_) | ExprKind::Float(_) => Ok(self.number()),
            ExprKind::String(_) => Ok(self.string()),
            ExprKind::Bool(_) => Ok(self.boolean()),
            ExprKind::Null | ExprKind::Undefined => Ok(Ty::Dyn),
            ExprKind::This => self.type_this(e.pos, "this"),
            ExprKind::Super => self.type_this(e.pos, "super"),
            ExprKind::Ident(name) => self.type_ident(e, name, in_field),
            ExprKind::Field(object, name) => self.type_field_access(e, object, name, in_field),
            ExprKind::Index(object, index) => {
                self.type_val(object)?;
                self.type_val(index)?;
                Ok(Ty::Dyn)
            }
            ExprKind::Call(callee, args) => self.type_call(e, callee, args),
            ExprKind::New(callee, args) => self.type_new(e, callee, args),
            ExprKind::Unary(op, operand) => self.type_unary(*op, operand),
            ExprKind::Update { target, .. } => {
                let t = self.type_val(target)?;
                self.unify(&t, &self.number(), target.pos)?;
                Ok(self.number())
            }
            ExprKind::Binary(op, a, b) => self.type_binary(*op, a, b, e.pos),
            ExprKind::Assign { op, target, value } => self.type_assign(*op, target, value, e.pos),
            ExprKind::Conditional(cond, a, b) => {
                let tc = self.type_val(cond)?;
                self.no_void(&tc, cond.pos)?;
                let ta = self.type_val(a)?;
                let tb = self.type_val(b)?;
                self.common_type(&ta, &tb, e.pos)
            }
            ExprKind::Array(items) => {
                for item in items {
                    let t = self.type_val(item)?;
                    self.no_void(&t, item.pos)?;
                }
                Ok(self.std_class("Array")?.map_or(Ty::Dyn, Ty::Class))
            }
            ExprKind::Object(fields) => {
                for (_, value) in fields {
                    let t = self.type_val(value)?;
                    self.no_void(&t, value.pos)?;
                }
                Ok(self.object())
            }
            ExprKind::Function(f) => self.type_lambda(f),
            ExprKind::Paren(inner) => self.type_val(inner),
            ExprKind::Sequence(items) => {
                let mut t = Ty::Void;
                for item in items {
                    t = self.type_val(item)?;
                }
                Ok(t)
            }
        }
    }

    /// MTASC's `no_void`: a `Void` result cannot be used as a value.
    pub(super) fn no_void(&self, t: &Ty, pos: Pos) -> R<()> {
        if *t == Ty::Void {
            return Err(self.error(pos, "Void where Object expected"));
        }
        Ok(())
    }

    fn type_this(&mut self, pos: Pos, word: &str) -> R<Ty> {
        let scope = self.scope();
        if scope.in_lambda {
            return Ok(Ty::Dyn);
        }
        if scope.in_static {
            return Err(self.error(pos, format!("Cannot access {word} in static function")));
        }
        let current = self.current;
        if word == "super" {
            return Ok(Ty::Class(self.classes.get(current).superclass.unwrap_or(current)));
        }
        Ok(Ty::Class(current))
    }

    /// MTASC's identifier lookup order: `with` objects, live locals, the class's own name,
    /// instance members, statics (inherited ones too), top-level functions, `_levelN`,
    /// then class names (imports included). Flash 8's leniency, a local whose block has
    /// ended, comes only where MTASC would find nothing: before class names. Frame code
    /// has no class around it, and a name found nowhere is looked up when the code runs.
    fn type_ident(&mut self, e: &Expr, name: &str, in_field: bool) -> R<Ty> {
        if let Some(t) = self.special_global(name)? {
            self.bind(e.id, Binding::Global(name.to_string()));
            return Ok(t);
        }
        if let Some(t) = self.with_lookup(name, e.pos)? {
            self.bind(e.id, Binding::With(name.to_string()));
            return Ok(t);
        }
        if let Some(t) = self.live_local(name) {
            self.bind(e.id, Binding::Local(name.to_string()));
            return Ok(t);
        }
        if !self.in_frame_code() {
            if let Some(t) = self.class_scope_ident(e, name)? {
                return Ok(t);
            }
        }
        if let Some((t, is_private)) = self.toplevel_lookup(name)? {
            let binding = match (name, is_private) {
                ("arguments", _) => Binding::Arguments,
                (_, true) => Binding::Global(name.to_string()),
                (_, false) => Binding::GlobalProperty(name.to_string()),
            };
            self.bind(e.id, binding);
            return Ok(t);
        }
        if is_level_name(name) {
            self.bind(e.id, Binding::Global(name.to_string()));
            return Ok(self.std_class("MovieClip")?.map_or(Ty::Dyn, Ty::Class));
        }
        if let Some(t) = self.ended_local(name, e.pos) {
            self.bind(e.id, Binding::Local(name.to_string()));
            return Ok(t);
        }
        if in_field {
            return Ok(Ty::Package(vec![name.to_string()]));
        }
        self.resolve_package(e)
    }

    /// In class code: the class's own name, its instance members, its statics (inherited
    /// ones too). Frame code has none of these (see `frame.rs`).
    fn class_scope_ident(&mut self, e: &Expr, name: &str) -> R<Option<Ty>> {
        let scope_class = self.name_scope_class();
        if name == self.classes.path(scope_class).name {
            self.bind(e.id, Binding::Class(self.classes.path(scope_class).clone()));
            return Ok(Some(Ty::Static(scope_class)));
        }
        if let Some(f) = self.classes.find_field(scope_class, name) {
            let t = f.ty.clone();
            if self.scope().in_static {
                return Err(self.error(e.pos, format!("Cannot access member variable {name} in static function")));
            }
            self.bind(e.id, Binding::Member(name.to_string()));
            return Ok(Some(t));
        }
        if let Some((owner, f)) = self.classes.find_static(scope_class, name) {
            let t = f.ty.clone();
            let class = self.classes.path(owner).clone();
            self.bind(e.id, Binding::Static { class, name: name.to_string() });
            return Ok(Some(t));
        }
        Ok(None)
    }

    /// The class whose own name, members and statics an unqualified name may mean: the
    /// current class, or in a function expression `Object` (MTASC types a function
    /// expression as a static function of `Object`, with the class's imports and private
    /// access), so the class's own members and statics are not in reach there.
    fn name_scope_class(&self) -> ClassId {
        if self.scope().in_lambda {
            self.known().object
        } else {
            self.current
        }
    }

    /// `_root` (a MovieClip) and `_global` are typed before any other lookup.
    fn special_global(&mut self, name: &str) -> R<Option<Ty>> {
        Ok(match name {
            "_root" => Some(self.std_class("MovieClip")?.map_or(Ty::Dyn, Ty::Class)),
            "_global" => Some(Ty::Dyn),
            _ => None,
        })
    }

    fn with_lookup(&mut self, name: &str, pos: Pos) -> R<Option<Ty>> {
        let Some(t) = self.scope().withs.last().cloned() else { return Ok(None) };
        match t {
            Ty::Class(c) => match self.classes.find_field(c, name).cloned() {
                None => Ok(None),
                Some(f) => {
                    if f.is_private && !self.classes.is_super(c, self.name_scope_class()) {
                        return Err(self.error(pos, "Cannot access private field"));
                    }
                    Ok(Some(f.ty))
                }
            },
            _ => Ok(Some(Ty::Dyn)),
        }
    }

    /// A static of the std's `TopLevel` class (`trace`, `getTimer`, `setInterval`, ...):
    /// its type, and whether it is private (not a property of `_global`).
    fn toplevel_lookup(&mut self, name: &str) -> R<Option<(Ty, bool)>> {
        let Some(top) = self.std_class("TopLevel")? else { return Ok(None) };
        Ok(self.classes.find_static(top, name).map(|(_, f)| (f.ty.clone(), f.is_private)))
    }

    /// A dotted name made only of identifiers that is not a variable: the longest prefix
    /// naming a class (through the imports too), then static fields of it.
    fn resolve_package(&mut self, e: &Expr) -> R<Ty> {
        let chain = dotted_chain(e);
        let names: Vec<String> = chain.iter().map(|(_, n, _)| n.clone()).collect();
        if names.is_empty() {
            return Ok(Ty::Dyn);
        }
        for candidate in self.package_candidates(&names) {
            for k in (candidate.offset..candidate.full.len()).rev() {
                let path = TypePath { package: candidate.full[..k].to_vec(), name: candidate.full[k].clone() };
                if let Some(class) = self.try_load(&path)? {
                    self.mark_import_used(candidate.import);
                    return self.finish_class_chain(&chain, k - candidate.offset, class);
                }
            }
        }
        if self.in_frame_code() {
            // Looked up by name when the frame runs, as the Flash 8 IDE wrote it.
            let (id, name, _) = &chain[0];
            self.bind(*id, Binding::Runtime(name.clone()));
            return Ok(Ty::Dyn);
        }
        let last = names.last().map(String::as_str).unwrap_or("");
        if last.starts_with(|c: char| c.is_ascii_uppercase()) {
            Err(self.error(e.pos, format!("Unknown class {}", names.join("."))))
        } else {
            Err(self.error(e.pos, format!("Unknown variable {}", names[0])))
        }
    }

    /// The full paths a dotted name may stand for: itself (or, if its first name is
    /// imported, the imported path), then each wildcard import's package before it.
    fn package_candidates(&self, names: &[String]) -> Vec<Candidate> {
        let imports = &self.classes.get(self.current).imports;
        let mut out = Vec::new();
        match imports.find(&names[0]) {
            Some(index) => {
                let p = &imports.paths[index].path;
                let mut full = p.package.clone();
                full.push(p.name.clone());
                full.extend(names[1..].iter().cloned());
                out.push(Candidate { full, offset: p.package.len(), import: ImportUse::Path(index) });
            }
            None => out.push(Candidate { full: names.to_vec(), offset: 0, import: ImportUse::None }),
        }
        for (index, w) in imports.wildcards.iter().enumerate() {
            let mut full = w.package.clone();
            full.extend(names.iter().cloned());
            out.push(Candidate { full, offset: w.package.len(), import: ImportUse::Wildcard(index) });
        }
        out
    }

    fn mark_import_used(&mut self, import: ImportUse) {
        let imports = &mut self.classes.get_mut(self.current).imports;
        match import {
            ImportUse::None => {}
            ImportUse::Path(i) => imports.paths[i].used = true,
            ImportUse::Wildcard(i) => imports.wildcards[i].used = true,
        }
    }

    /// `chain[..=class_end]` names `class`; the rest are fields, the first a static.
    fn finish_class_chain(&mut self, chain: &[(NodeId, String, Pos)], class_end: usize, class: ClassId) -> R<Ty> {
        let path = self.classes.path(class).clone();
        for (id, _, _) in &chain[..=class_end] {
            self.bind(*id, Binding::Class(path.clone()));
        }
        let mut t = Ty::Static(class);
        for (id, name, pos) in &chain[class_end + 1..] {
            let object = t.clone();
            t = self.type_field(&object, name, *pos)?;
            if let Ty::Static(c) = object {
                self.bind_static_access(*id, c, name);
            }
        }
        Ok(t)
    }

    /// `Class.name` is compiled as an access to the class declaring the static (MTASC
    /// rewrites inherited statics so); `prototype` stays on the class named.
    fn bind_static_access(&mut self, id: NodeId, class: ClassId, name: &str) {
        let owner = if name == "prototype" {
            class
        } else {
            self.classes.find_static(class, name).map_or(class, |(owner, _)| owner)
        };
        let class = self.classes.path(owner).clone();
        self.bind(id, Binding::Static { class, name: name.to_string() });
    }

    fn type_field_access(&mut self, e: &Expr, object: &Expr, name: &str, in_field: bool) -> R<Ty> {
        let t = self.type_expr(object, true)?;
        if let Ty::Package(mut names) = t {
            if in_field {
                names.push(name.to_string());
                return Ok(Ty::Package(names));
            }
            return self.resolve_package(e);
        }
        let result = self.type_field(&t, name, e.pos)?;
        if let Ty::Static(c) = t {
            self.bind_static_access(e.id, c, name);
        }
        Ok(result)
    }

    /// MTASC's `type_field`: `t has no field f` on a class not declared `dynamic`;
    /// private fields only from the class or its subclasses.
    pub(super) fn type_field(&mut self, t: &Ty, name: &str, pos: Pos) -> R<Ty> {
        match self.classes.resolve(t, name) {
            None => {
                if !self.classes.is_dynamic(t) {
                    let (shown, kind) = match t {
                        Ty::Static(c) => (self.classes.show(&Ty::Class(*c)), "static "),
                        _ => (self.classes.show(t), ""),
                    };
                    return Err(self.error(pos, format!("{shown} has no {kind}field {name}")));
                }
                Ok(Ty::Dyn)
            }
            Some(f) => {
                if f.is_private {
                    if let Ty::Class(c) | Ty::Static(c) = t {
                        if !self.classes.is_super(*c, self.current) {
                            return Err(self.error(pos, format!("Cannot access private field {name}")));
                        }
                    }
                }
                Ok(f.ty)
            }
        }
    }

    fn type_call(&mut self, e: &Expr, callee: &Expr, args: &[Expr]) -> R<Ty> {
        if matches!(callee.kind, ExprKind::Super) {
            self.scope_mut().facts.super_ = true;
            return self.type_super_call(e, args);
        }
        let t = self.type_val(callee)?;
        self.bind_builtin(callee, args.len());
        match &t {
            Ty::Function(formals, ret) => {
                for (i, arg) in args.iter().enumerate() {
                    let ta = self.type_val(arg)?;
                    if let Some(formal) = formals.get(i) {
                        self.unify(&ta, formal, arg.pos)?;
                    }
                }
                Ok((**ret).clone())
            }
            Ty::Dyn => self.type_free_args(args).map(|()| Ty::Dyn),
            Ty::Class(c) if self.classes.is_function(*c) => self.type_free_args(args).map(|()| Ty::Dyn),
            Ty::Static(c) if args.len() == 1 => {
                // A cast: `Type(value)`.
                self.type_val(&args[0])?;
                Ok(Ty::Class(*c))
            }
            _ => Err(self.error(callee.pos, format!("Cannot call non-function object {}", self.classes.show(&t)))),
        }
    }

    /// A call MTASC compiles to an action (`int(x)`: ToInteger) is bound to that built-in.
    /// MTASC's genSwf.ml decides by the name as written, so a local of that name is the
    /// built-in too (`var int = ...; int(x)` is ToInteger in MTASC 1.14's SWF); a member,
    /// static or `with` lookup of the name, which its typer resolved first, is called.
    fn bind_builtin(&mut self, callee: &Expr, args: usize) {
        let callee = strip_parens(callee);
        let ExprKind::Ident(name) = &callee.kind else { return };
        let by_name = matches!(
            self.classes.get(self.current).bindings.get(&callee.id),
            Some(Binding::Global(_) | Binding::Local(_))
        );
        if let Some(builtin) = Builtin::of(name, args).filter(|_| by_name) {
            self.bind(callee.id, Binding::Builtin(builtin));
        }
    }

    fn type_free_args(&mut self, args: &[Expr]) -> R<()> {
        for arg in args {
            let t = self.type_val(arg)?;
            self.no_void(&t, arg.pos)?;
        }
        Ok(())
    }

    fn type_super_call(&mut self, e: &Expr, args: &[Expr]) -> R<Ty> {
        if !self.scope().in_constructor {
            return Err(self.error(e.pos, "Super constructor can only be called in class constructor"));
        }
        let mut types = Vec::with_capacity(args.len());
        for arg in args {
            types.push(self.type_val(arg)?);
        }
        let current = self.current;
        let constructor = self.classes.get(current).superclass.and_then(|s| self.classes.get(s).constructor.clone());
        if let Some(ctor) = constructor {
            self.unify(&Ty::Function(types, Box::new(Ty::Void)), &ctor.ty, e.pos)?;
        }
        Ok(Ty::Void)
    }

    fn type_new(&mut self, e: &Expr, callee: &Expr, args: &[Expr]) -> R<Ty> {
        let mut types = Vec::with_capacity(args.len());
        for arg in args {
            types.push(self.type_val(arg)?);
        }
        let t = self.type_val(callee)?;
        match t {
            Ty::Static(c) => {
                if let Some(ctor) = self.classes.get(c).constructor.clone() {
                    if ctor.is_private && !self.classes.is_super(c, self.current) {
                        return Err(self.error(e.pos, "Cannot call private constructor"));
                    }
                    self.unify(&Ty::Function(types, Box::new(Ty::Dyn)), &ctor.ty, e.pos)?;
                }
                Ok(Ty::Class(c))
            }
            Ty::Dyn => Ok(Ty::Dyn),
            Ty::Class(c) if self.classes.is_function(c) => Ok(Ty::Dyn),
            _ => Err(self.error(e.pos, format!("Invalid type : {} for new call", self.classes.show(&t)))),
        }
    }

    fn type_unary(&mut self, op: UnaryOp, operand: &Expr) -> R<Ty> {
        let t = self.type_val(operand)?;
        match op {
            UnaryOp::Not => {
                self.no_void(&t, operand.pos)?;
                Ok(self.boolean())
            }
            UnaryOp::Neg | UnaryOp::Plus | UnaryOp::BitNot => {
                self.unify(&t, &self.number(), operand.pos)?;
                Ok(self.number())
            }
            UnaryOp::TypeOf => Ok(self.string()),
            UnaryOp::Delete | UnaryOp::Void => Ok(Ty::Dyn),
        }
    }

    fn type_binary(&mut self, op: BinaryOp, a: &Expr, b: &Expr, pos: Pos) -> R<Ty> {
        let ta = self.type_val(a)?;
        let tb = self.type_val(b)?;
        self.no_void(&ta, a.pos)?;
        self.no_void(&tb, b.pos)?;
        self.binary_result(op, &ta, &tb, pos)
    }

    /// MTASC's operator rules: `+` is numeric on two Numbers, `Any` with an `Any`, else
    /// String; other arithmetic needs Numbers; comparisons give Boolean; `&&`/`||` give
    /// the common type.
    fn binary_result(&mut self, op: BinaryOp, ta: &Ty, tb: &Ty, pos: Pos) -> R<Ty> {
        use BinaryOp::*;
        match op {
            Add => {
                if *ta == Ty::Dyn || *tb == Ty::Dyn {
                    Ok(Ty::Dyn)
                } else if *ta == self.number() && *tb == self.number() {
                    Ok(self.number())
                } else {
                    Ok(self.string())
                }
            }
            Sub | Mul | Div | Mod | Shl | Shr | UShr | BitAnd | BitOr | BitXor => {
                let n = self.number();
                self.unify(ta, &n, pos)?;
                self.unify(tb, &n, pos)?;
                Ok(n)
            }
            Eq | NotEq | StrictEq | StrictNotEq | Lt | LtEq | Gt | GtEq | InstanceOf | In => Ok(self.boolean()),
            And | Or => self.common_type(ta, tb, pos),
        }
    }

    fn type_assign(&mut self, op: Option<BinaryOp>, target: &Expr, value: &Expr, pos: Pos) -> R<Ty> {
        let tt = self.type_val(target)?;
        let tv = self.type_val(value)?;
        self.no_void(&tt, target.pos)?;
        self.no_void(&tv, value.pos)?;
        match op {
            None => self.unify(&tv, &tt, pos)?,
            Some(op) => {
                let t = self.binary_result(op, &tt, &tv, pos)?;
                self.unify(&t, &tt, pos)?;
            }
        }
        Ok(tt)
    }

    /// MTASC's `tcommon`: the type of `c ? a : b` and `a || b`.
    pub(super) fn common_type(&mut self, ta: &Ty, tb: &Ty, pos: Pos) -> R<Ty> {
        match (ta, tb) {
            (Ty::Void, Ty::Void) => Ok(Ty::Void),
            (Ty::Void, _) | (_, Ty::Void) => {
                Err(self.error(pos, format!("{} should be {}", self.classes.show(ta), self.classes.show(tb))))
            }
            (Ty::Dyn, _) | (_, Ty::Dyn) | (Ty::Package(_), _) | (_, Ty::Package(_)) => Ok(Ty::Dyn),
            (Ty::Function(..) | Ty::Static(_), _) => match self.std_class("Function")? {
                Some(f) => self.common_type(&Ty::Class(f), tb, pos),
                None => Ok(Ty::Dyn),
            },
            (_, Ty::Function(..) | Ty::Static(_)) => match self.std_class("Function")? {
                Some(f) => self.common_type(ta, &Ty::Class(f), pos),
                None => Ok(Ty::Dyn),
            },
            (Ty::Class(a), Ty::Class(b)) => Ok(Ty::Class(self.classes.common_class(*a, *b, self.known().object))),
        }
    }

    /// A function expression: typed as MTASC does, like a static function of the class
    /// that sees the enclosing functions' locals.
    pub(super) fn type_lambda(&mut self, f: &Function) -> R<Ty> {
        self.type_function(f, f.pos, super::stmt::FunctionKind::Lambda)
    }
}

#[derive(Clone, Copy)]
enum ImportUse {
    None,
    Path(usize),
    Wildcard(usize),
}

struct Candidate {
    full: Vec<String>,
    /// How many leading names come from an import (not in the expression).
    offset: usize,
    import: ImportUse,
}

/// The identifier and field nodes of `a.b.c`, outermost last.
fn dotted_chain(e: &Expr) -> Vec<(NodeId, String, Pos)> {
    match &e.kind {
        ExprKind::Ident(name) => vec![(e.id, name.clone(), e.pos)],
        ExprKind::Field(object, name) => {
            let mut chain = dotted_chain(object);
            chain.push((e.id, name.clone(), e.pos));
            chain
        }
        ExprKind::Paren(inner) => dotted_chain(inner),
        _ => Vec::new(),
    }
}

/// `_level0`, `_level12`: the movie clips of loaded levels.
fn is_level_name(name: &str) -> bool {
    name.strip_prefix("_level").is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
}

fn strip_parens(e: &Expr) -> &Expr {
    match &e.kind {
        ExprKind::Paren(inner) => strip_parens(inner),
        _ => e,
    }
}
