//! Loading classes: finding and parsing their files, resolving type names, building each
//! class's fields from its member signatures, and the interface check.

use std::collections::BTreeMap;

use rustc_hash::{FxHashMap, FxHashSet};
use std::sync::Arc;

use super::types::{ClassId, ClassInfo, Field, ImportPath, ImportWild, Imports, Ty};
use super::{Pending, Typer, R};
use crate::ast::{AccessorKind, ClassDecl, Function, Member, Module, TypePath, TypeRef, Visibility};
use crate::error::{Diagnostic, Pos, SourceFile};
use crate::parser;

impl<'a> Typer<'a> {
    /// A class named on the command line. Like MTASC, the class a file declares is
    /// accepted even if its name differs from the one derived from the file name.
    pub(super) fn load_root(&mut self, path: &TypePath) -> R<ClassId> {
        if let Some(id) = self.classes.lookup(path) {
            return Ok(id);
        }
        match self.load_file(path, true)? {
            Some(id) => Ok(id),
            None => Err(Diagnostic::plain(format!("class not found : {}", path.dotted()))),
        }
    }

    /// A class needed at `pos`: `class not found : a.B` when the class path lacks it.
    pub(super) fn load_class(&mut self, path: &TypePath, pos: Pos) -> R<ClassId> {
        match self.try_load(path)? {
            Some(id) => Ok(id),
            None => Err(self.error(pos, format!("class not found : {}", path.dotted()))),
        }
    }

    /// The class if loaded or loadable; `None` when no file on the class path holds it.
    /// Errors in the file found (syntax, types of its members) are errors.
    pub(super) fn try_load(&mut self, path: &TypePath) -> R<Option<ClassId>> {
        if let Some(id) = self.classes.lookup(path) {
            return Ok(Some(id));
        }
        self.load_file(path, false)
    }

    /// Parses the file of `requested` and builds its class (`from_argv` for a class named
    /// on the command line, whose file may declare another name).
    fn load_file(&mut self, requested: &TypePath, from_argv: bool) -> R<Option<ClassId>> {
        let Some((shown, text)) = self.cp.find(requested) else { return Ok(None) };
        let file = self.sources.add(SourceFile::new(shown, text));
        let (parsed, warnings) = parser::parse_module_warning(file, &self.sources.get(file).text);
        self.warnings.extend(warnings);
        let module = parsed?;
        let parsed_line = format!("Parsed {}", self.sources.get(file).path);
        self.note_verbose(|| parsed_line);
        let declared = module.class.path.clone();
        if declared != *requested && !from_argv {
            if declared.dotted().eq_ignore_ascii_case(&requested.dotted()) {
                // A file system ignoring case found `a.b` for `A.b`: not this class.
                return Ok(None);
            }
            return Err(class_name_mistake(self, &module.class, requested));
        }
        if self.classes.lookup(&declared).is_some() {
            return Err(self.error(
                module.class.pos,
                format!(
                    "Redefinition of class {}, please check using -v that the file is not referenced several times",
                    declared.dotted()
                ),
            ));
        }
        let more_classes = module.more_classes.clone();
        let id = self.define_class(file, module)?;
        // MTASC's typer takes a file's classes in turn once the first is built.
        if let Some(more) = more_classes.first() {
            if more.path != *requested && !from_argv {
                return Err(class_name_mistake(self, more, requested));
            }
            return Err(self.error(more.pos, "Cannot declare several classes in same file"));
        }
        Ok(Some(id))
    }

    pub(super) fn define_class(&mut self, file: crate::error::FileId, module: Module) -> R<ClassId> {
        let decl = &module.class;
        let mut imports = imports_of(&module);
        imports.paths.push(ImportPath {
            short: decl.path.name.clone(),
            path: decl.path.clone(),
            pos: decl.name_pos,
            used: true,
        });
        let info = ClassInfo {
            path: decl.path.clone(),
            file,
            intrinsic: decl.is_intrinsic || self.is_component(&decl.path),
            interface: decl.is_interface,
            dynamic: decl.is_dynamic,
            superclass: None,
            interfaces: Vec::new(),
            fields: BTreeMap::new(),
            statics: BTreeMap::new(),
            constructor: None,
            imports,
            bindings: FxHashMap::default(),
            package_hidden: FxHashSet::default(),
            renewed_locals: FxHashSet::default(),
            functions: FxHashMap::default(),
            module: Arc::new(module),
        };
        let id = self.classes.insert(info);
        let saved = std::mem::replace(&mut self.current, id);
        let result = self.build_class(id);
        self.current = saved;
        result.map(|()| id)
    }

    /// With `-mx`, MTASC takes every class of the `mx` package as precompiled.
    pub(super) fn is_component(&self, path: &TypePath) -> bool {
        self.opts.components && path.package.first().is_some_and(|p| p == "mx")
    }

    fn build_class(&mut self, id: ClassId) -> R<()> {
        let module = self.classes.get(id).module.clone();
        let decl = &module.class;
        check_duplicate_imports(self, &module)?;
        self.resolve_heritage(id, decl)?;
        for (index, member) in decl.members.iter().enumerate() {
            self.add_member(id, decl, index, member)?;
        }
        if self.opts.wimp && !self.is_component(&decl.path) {
            self.pending.push(Pending::ImportCheck { class: id });
        }
        Ok(())
    }

    /// Superclass and interfaces, with MTASC's checks, reported (as MTASC does) over
    /// the class body.
    fn resolve_heritage(&mut self, id: ClassId, decl: &ClassDecl) -> R<()> {
        let is_interface = decl.is_interface;
        let at = decl.body_pos;
        if !is_interface && decl.extends.len() > 1 {
            return Err(self.error(at, "Multiple inheritance is not allowed"));
        }
        let mut extended = Vec::new();
        for t in &decl.extends {
            let c = self.resolve_type(&t.path, at)?;
            if is_interface && !self.classes.get(c).interface {
                return Err(self.error(at, "Interface cannot extends a class"));
            }
            if self.classes.is_super(id, c) || c == id {
                return Err(self.error(t.pos, format!("Cyclic inheritance : {}", decl.path.dotted())));
            }
            extended.push(c);
        }
        let superclass = match extended.first() {
            Some(&c) => Some(c),
            None if self.is_object(&decl.path) => None,
            None => Some(self.object_class(decl.pos)?),
        };
        if let Some(s) = superclass {
            if self.classes.get(s).interface && !is_interface {
                return Err(self.error(at, "Cannot extends an interface"));
            }
        }
        let mut interfaces: Vec<ClassId> = extended.iter().skip(1).copied().collect();
        for t in &decl.implements {
            let c = self.resolve_type(&t.path, at)?;
            if is_interface {
                return Err(self.error(at, "Interface cannot implements another interface, use extends"));
            }
            if !self.classes.get(c).interface {
                return Err(self.error(at, "Cannot implements a class"));
            }
            interfaces.push(c);
        }
        let info = self.classes.get_mut(id);
        info.superclass = superclass;
        info.interfaces = interfaces;
        Ok(())
    }

    fn is_object(&self, path: &TypePath) -> bool {
        path.package.is_empty() && path.name == "Object"
    }

    fn object_class(&mut self, pos: Pos) -> R<ClassId> {
        match self.known {
            Some(k) => Ok(k.object),
            None => self.load_class(&TypePath::simple("Object"), pos),
        }
    }

    fn add_member(&mut self, id: ClassId, decl: &ClassDecl, index: usize, member: &Member) -> R<()> {
        // A precompiled component's code is neither typed nor generated.
        let typed = !self.is_component(&decl.path);
        match member {
            Member::Var(v) => {
                if decl.is_interface {
                    return Err(self.error(v.pos, "Interface cannot contain variable declaration"));
                }
                let t = self.type_opt(v.ty.as_ref(), v.pos)?;
                let private = v.visibility == Visibility::Private;
                self.add_field(id, &v.name, v.is_static, private, AccessorKind::Normal, t, v.pos)?;
                if v.init.is_some() && typed {
                    self.pending.push(Pending::VarInit { class: id, member: index });
                }
            }
            Member::Function(f) => {
                let t = self.signature(&f.func, f.pos)?;
                let private = f.visibility == Visibility::Private;
                if f.name == decl.path.name {
                    self.set_constructor(id, decl, f.func.ret.as_ref(), private, t, f.pos)?;
                } else {
                    self.add_field(id, &f.name, f.is_static, private, f.kind, t, f.pos)?;
                }
                if f.func.body.is_some() && typed {
                    self.pending.push(Pending::Method { class: id, member: index });
                }
            }
        }
        Ok(())
    }

    fn set_constructor(
        &mut self,
        id: ClassId,
        decl: &ClassDecl,
        ret: Option<&TypeRef>,
        private: bool,
        t: Ty,
        pos: Pos,
    ) -> R<()> {
        if ret.is_some() {
            return Err(self.error(pos, "Constructor return type should not be specified"));
        }
        if decl.is_interface {
            return Err(self.error(pos, "Interface can't have a constructor"));
        }
        if self.classes.get(id).constructor.is_some() {
            return Err(self.error(pos, "Duplicate constructor"));
        }
        self.classes.get_mut(id).constructor = Some(Field { name: decl.path.name.clone(), ty: t, is_private: private, pos });
        Ok(())
    }

    /// MTASC's `add_class_field`: a getter or setter also defines `__get__name` or
    /// `__set__name`, and the property `name` typed as the value it gets or sets.
    #[allow(clippy::too_many_arguments)]
    fn add_field(
        &mut self,
        id: ClassId,
        name: &str,
        is_static: bool,
        private: bool,
        kind: AccessorKind,
        t: Ty,
        pos: Pos,
    ) -> R<()> {
        let interface = self.classes.get(id).interface;
        if private && interface {
            return Err(self.error(pos, "Private fields are not possible in interfaces"));
        }
        if is_static && interface {
            return Err(self.error(pos, "Static fields are not possible in interfaces"));
        }
        match kind {
            AccessorKind::Normal => {
                let c = self.classes.get(id);
                if c.fields.contains_key(name) || c.statics.contains_key(name) {
                    return Err(self.error(pos, format!("Field redefiniton : {name}")));
                }
                let field = Field { name: name.to_string(), ty: t, is_private: private, pos };
                let c = self.classes.get_mut(id);
                let table = if is_static { &mut c.statics } else { &mut c.fields };
                table.insert(name.to_string(), field);
                Ok(())
            }
            AccessorKind::Getter | AccessorKind::Setter => {
                let prefix = if kind == AccessorKind::Getter { "__get__" } else { "__set__" };
                self.add_field(id, &format!("{prefix}{name}"), is_static, private, AccessorKind::Normal, t.clone(), pos)?;
                let value = self.property_type(kind, &t, pos)?;
                self.add_property(id, name, is_static, private, value, pos)
            }
        }
    }

    fn property_type(&self, kind: AccessorKind, t: &Ty, pos: Pos) -> R<Ty> {
        let Ty::Function(args, ret) = t else { return Ok(Ty::Dyn) };
        if kind == AccessorKind::Getter {
            return Ok((**ret).clone());
        }
        if args.len() != 1 {
            return Err(self.error(pos, "Setter can only have one parameter"));
        }
        if **ret != Ty::Void && **ret != Ty::Dyn {
            return Err(self.error(pos, "Setter should not return any value"));
        }
        Ok(args[0].clone())
    }

    fn add_property(&mut self, id: ClassId, name: &str, is_static: bool, private: bool, t: Ty, pos: Pos) -> R<()> {
        let c = self.classes.get(id);
        let existing = if is_static { c.statics.get(name) } else { c.fields.get(name) }.cloned();
        let mut t = t;
        if let Some(other) = &existing {
            let agreed = self.unify(&other.ty, &t, other.pos).and_then(|()| self.unify(&t, &other.ty, pos));
            match agreed {
                Ok(()) => {}
                // MTASC with -mx forgives the disagreement and keeps the first type.
                Err(_) if self.opts.components => t = other.ty.clone(),
                Err(e) => return Err(e),
            }
            if other.is_private != private {
                return Err(self.error(pos, "Getter and setter have different public/private visibility"));
            }
        }
        let field = Field { name: name.to_string(), ty: t, is_private: private, pos };
        let c = self.classes.get_mut(id);
        let table = if is_static { &mut c.statics } else { &mut c.fields };
        table.insert(name.to_string(), field);
        Ok(())
    }

    /// A function's type from its annotations (MTASC: untyped parameters are `Any`; see
    /// [`Self::return_type`] for the result).
    pub(super) fn signature(&mut self, f: &Function, pos: Pos) -> R<Ty> {
        let mut params = Vec::with_capacity(f.params.len());
        for p in &f.params {
            params.push(self.type_opt(p.ty.as_ref(), pos)?);
        }
        let ret = self.return_type(f, pos)?;
        Ok(Ty::Function(params, Box::new(ret)))
    }

    /// MTASC's `ret_opt`: a body that never returns a value makes the function `Void`
    /// (an error if it was declared to return something); otherwise the annotation, or
    /// `Any` without one.
    pub(super) fn return_type(&mut self, f: &Function, pos: Pos) -> R<Ty> {
        if let Some(body) = &f.body {
            if !body.stmts.iter().any(|s| super::stmt::has_return(s, false)) {
                return match &f.ret {
                    None => Ok(Ty::Void),
                    Some(t) if is_void(&t.path) => Ok(Ty::Void),
                    Some(t) => Err(self.error(pos, format!("Missing return of type {}", t.path.dotted()))),
                };
            }
        }
        self.type_opt(f.ret.as_ref(), pos)
    }

    /// MTASC's `t_opt`: the type an annotation names, `Any` without one (an error in
    /// strict mode, except in intrinsic classes).
    pub(super) fn type_opt(&mut self, t: Option<&TypeRef>, pos: Pos) -> R<Ty> {
        match t {
            None => {
                // The class as declared: -mx components stay subject to -strict, as in MTASC.
                if self.opts.strict && !self.classes.get(self.current).module.class.is_intrinsic {
                    return Err(self.error(pos, "Type required in strict mode"));
                }
                Ok(Ty::Dyn)
            }
            Some(t) if is_void(&t.path) => Ok(Ty::Void),
            Some(t) => Ok(Ty::Class(self.resolve_type(&t.path, pos)?)),
        }
    }

    /// MTASC's `resolve_path`: a type name as written in the current class. A short name
    /// is looked up in the wildcard imports first, then the named imports, then as a
    /// top-level class.
    pub(super) fn resolve_type(&mut self, path: &TypePath, pos: Pos) -> R<ClassId> {
        if !path.package.is_empty() {
            return self.load_class(path, pos);
        }
        let wildcards = self.classes.get(self.current).imports.wildcards.clone();
        for (index, w) in wildcards.iter().enumerate() {
            let candidate = TypePath { package: w.package.clone(), name: path.name.clone() };
            if let Some(id) = self.try_load(&candidate)? {
                self.classes.get_mut(self.current).imports.wildcards[index].used = true;
                return Ok(id);
            }
        }
        if let Some(index) = self.classes.get(self.current).imports.find(&path.name) {
            let full = self.classes.get(self.current).imports.paths[index].path.clone();
            let id = self.load_class(&full, pos)?;
            self.classes.get_mut(self.current).imports.paths[index].used = true;
            return Ok(id);
        }
        self.load_class(path, pos)
    }

    pub(super) fn warn_unused_imports(&mut self, class: ClassId) {
        let imports = self.classes.get(class).imports.clone();
        for p in imports.paths.iter().filter(|p| !p.used) {
            self.warnings.push(Diagnostic::warning(crate::error::Phase::Type, p.pos, "import not used"));
        }
        for w in imports.wildcards.iter().filter(|w| !w.used) {
            self.warnings.push(Diagnostic::warning(crate::error::Phase::Type, w.pos, "import not used"));
        }
    }

    /// Every class implements every member of its interfaces, publicly, with the same type.
    pub(super) fn check_interfaces(&mut self) -> R<()> {
        for id in 0..self.classes.list.len() {
            let mut interfaces = Vec::new();
            for &i in &self.classes.get(id).interfaces {
                self.collect_interface_chain(i, &mut interfaces);
            }
            for i in interfaces {
                self.check_implements(id, i)?;
            }
        }
        Ok(())
    }

    fn collect_interface_chain(&self, i: ClassId, out: &mut Vec<ClassId>) {
        if out.contains(&i) {
            return;
        }
        out.push(i);
        let info = self.classes.get(i);
        let parents = info.superclass.into_iter().chain(info.interfaces.iter().copied());
        for p in parents.collect::<Vec<_>>() {
            if self.classes.get(p).interface {
                self.collect_interface_chain(p, out);
            }
        }
    }

    fn check_implements(&self, class: ClassId, interface: ClassId) -> R<()> {
        let c = self.classes.get(class);
        let iname = self.classes.path(interface).dotted();
        for f in self.classes.get(interface).fields.values() {
            let Some(found) = self.classes.find_field(class, &f.name) else {
                return Err(self.error(
                    Pos::new(c.file, 0, 0),
                    format!("Missing field {} required by {}", f.name, iname),
                ));
            };
            if found.is_private {
                return Err(self.error(
                    found.pos,
                    format!("Field {} is declared in an interface and should be public", f.name),
                ));
            }
            self.unify(&found.ty, &f.ty, found.pos)?;
            if !self.same_signature(true, &f.ty, &found.ty) {
                return Err(self.error(
                    found.pos,
                    format!("Field {} type is different from the one defined in {}", f.name, iname),
                ));
            }
        }
        Ok(())
    }

    /// MTASC's `loopeq`: the implementation's type matches the interface's, parameters
    /// contravariant and results covariant.
    fn same_signature(&self, variance: bool, t1: &Ty, t2: &Ty) -> bool {
        match (t1, t2) {
            (Ty::Void, Ty::Void) | (Ty::Dyn, _) => true,
            (Ty::Class(a), Ty::Class(b)) => {
                if self.classes.path(*a) == self.classes.path(*b) {
                    return true;
                }
                let common = self.classes.common_class(*a, *b, self.known().object);
                if common == *a {
                    variance
                } else if common == *b {
                    !variance
                } else {
                    false
                }
            }
            (Ty::Function(a1, r1), Ty::Function(a2, r2)) if a1.len() == a2.len() => {
                a1.iter().zip(a2.iter()).all(|(x, y)| self.same_signature(true, x, y))
                    && self.same_signature(false, r1, r2)
            }
            _ => false,
        }
    }
}

fn is_void(path: &TypePath) -> bool {
    path.package.is_empty() && path.name == "Void"
}

fn imports_of(module: &Module) -> Imports {
    let mut imports = Imports::default();
    for imp in &module.imports {
        match &imp.name {
            Some(name) => imports.paths.push(ImportPath {
                short: name.clone(),
                path: TypePath { package: imp.package.clone(), name: name.clone() },
                pos: imp.pos,
                used: false,
            }),
            None => imports.wildcards.push(ImportWild { package: imp.package.clone(), pos: imp.pos, used: false }),
        }
    }
    imports
}

/// MTASC: two imports of the same short name are an error.
fn check_duplicate_imports(typer: &Typer, module: &Module) -> R<()> {
    let mut seen: Vec<&str> = Vec::new();
    for imp in &module.imports {
        if let Some(name) = &imp.name {
            if seen.contains(&name.as_str()) {
                return Err(typer.error(imp.pos, "Duplicate Import"));
            }
            seen.push(name);
        }
    }
    Ok(())
}

/// MTASC's `class name mistake`, over the body of the class declared in the wrong file.
fn class_name_mistake(typer: &Typer, declared: &ClassDecl, requested: &TypePath) -> Diagnostic {
    typer.error(declared.body_pos, format!("class name mistake : should be {}", requested.dotted()))
}
