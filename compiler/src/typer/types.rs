//! The typer's own view of types and classes, with MTASC's subtyping rules.

use std::collections::BTreeMap;

use rustc_hash::{FxHashMap, FxHashSet};
use std::sync::Arc;

use crate::ast::{Module, NodeId, TypePath};
use crate::error::{FileId, Pos};
use crate::tast::{Binding, FunctionScope};

/// Index of a loaded class in the typer's class table.
pub type ClassId = usize;

/// A static type, as MTASC's `type_decl`.
#[derive(Clone, Debug, PartialEq)]
pub enum Ty {
    Void,
    /// Unknown: accepts and is accepted by everything (MTASC prints it `Any`).
    Dyn,
    /// An instance of a class or interface.
    Class(ClassId),
    /// The class itself, as a value (`Math` in `Math.PI`); MTASC prints it `#Math`.
    Static(ClassId),
    Function(Vec<Ty>, Box<Ty>),
    /// A dotted name not resolved yet (`flash.geom` while typing `flash.geom.Point`).
    Package(Vec<String>),
}

#[derive(Clone, Debug)]
pub struct Field {
    pub name: String,
    pub ty: Ty,
    pub is_private: bool,
    pub pos: Pos,
}

#[derive(Clone, Debug)]
pub struct ImportPath {
    pub short: String,
    pub path: TypePath,
    pub pos: Pos,
    pub used: bool,
}

#[derive(Clone, Debug)]
pub struct ImportWild {
    pub package: Vec<String>,
    pub pos: Pos,
    pub used: bool,
}

/// The imports of one file, in source order (so that `-wimp` warnings come out in order).
#[derive(Clone, Debug, Default)]
pub struct Imports {
    pub paths: Vec<ImportPath>,
    pub wildcards: Vec<ImportWild>,
}

impl Imports {
    pub fn find(&self, short: &str) -> Option<usize> {
        self.paths.iter().position(|i| i.short == short)
    }
}

pub struct ClassInfo {
    pub path: TypePath,
    pub file: FileId,
    pub module: Arc<Module>,
    pub intrinsic: bool,
    pub interface: bool,
    pub dynamic: bool,
    /// `None` only for the root class (`Object`), or while the class is being loaded.
    pub superclass: Option<ClassId>,
    /// Implemented interfaces; for an interface, the extended ones after the first.
    pub interfaces: Vec<ClassId>,
    pub fields: BTreeMap<String, Field>,
    pub statics: BTreeMap<String, Field>,
    pub constructor: Option<Field>,
    pub imports: Imports,
    pub bindings: FxHashMap<NodeId, Binding>,
    pub package_hidden: FxHashSet<NodeId>,
    /// See `TypedClass::renewed_locals`.
    pub renewed_locals: FxHashSet<Pos>,
    /// See `TypedClass::functions`.
    pub functions: FxHashMap<Pos, FunctionScope>,
}

/// The class table and the rules that only need it.
#[derive(Default)]
pub struct Classes {
    pub list: Vec<ClassInfo>,
    by_path: FxHashMap<TypePath, ClassId>,
}

impl Classes {
    pub fn get(&self, id: ClassId) -> &ClassInfo {
        &self.list[id]
    }

    pub fn get_mut(&mut self, id: ClassId) -> &mut ClassInfo {
        &mut self.list[id]
    }

    pub fn lookup(&self, path: &TypePath) -> Option<ClassId> {
        self.by_path.get(path).copied()
    }

    pub fn insert(&mut self, info: ClassInfo) -> ClassId {
        let id = self.list.len();
        self.by_path.insert(info.path.clone(), id);
        self.list.push(info);
        id
    }

    pub fn path(&self, id: ClassId) -> &TypePath {
        &self.list[id].path
    }

    /// The class and its superclasses, nearest first. Stops on a cycle (which the loader
    /// reports) instead of looping.
    pub fn ancestry(&self, id: ClassId) -> Vec<ClassId> {
        let mut chain = vec![id];
        let mut cur = id;
        while let Some(s) = self.list[cur].superclass {
            if chain.contains(&s) {
                break;
            }
            chain.push(s);
            cur = s;
        }
        chain
    }

    /// MTASC's `is_super sup c`: `sup` is `c` or one of its superclasses.
    pub fn is_super(&self, sup: ClassId, c: ClassId) -> bool {
        self.ancestry(c).contains(&sup)
    }

    /// `c` is `target`, extends it, or implements it (directly or through ancestors).
    pub fn is_subtype(&self, c: ClassId, target: ClassId) -> bool {
        let mut seen = Vec::new();
        self.subtype_walk(c, target, &mut seen)
    }

    fn subtype_walk(&self, c: ClassId, target: ClassId, seen: &mut Vec<ClassId>) -> bool {
        if c == target {
            return true;
        }
        if seen.contains(&c) {
            return false;
        }
        seen.push(c);
        let info = &self.list[c];
        info.interfaces.iter().any(|&i| self.subtype_walk(i, target, seen))
            || info.superclass.is_some_and(|s| self.subtype_walk(s, target, seen))
    }

    pub fn is_root(&self, c: ClassId) -> bool {
        self.list[c].superclass.is_none()
    }

    /// The class is `Function` or extends it.
    pub fn is_function(&self, c: ClassId) -> bool {
        self.ancestry(c).iter().any(|&a| {
            let p = &self.list[a].path;
            p.package.is_empty() && p.name == "Function"
        })
    }

    /// Finds an instance field in the class or its ancestors.
    pub fn find_field(&self, c: ClassId, name: &str) -> Option<&Field> {
        self.ancestry(c).into_iter().find_map(|a| self.list[a].fields.get(name))
    }

    /// Finds a static in the class or its ancestors, with the class declaring it.
    pub fn find_static(&self, c: ClassId, name: &str) -> Option<(ClassId, &Field)> {
        self.ancestry(c).into_iter().find_map(|a| self.list[a].statics.get(name).map(|f| (a, f)))
    }

    /// MTASC's `resolve`: the field `name` of a value of type `t`.
    pub fn resolve(&self, t: &Ty, name: &str) -> Option<Field> {
        match t {
            Ty::Void | Ty::Dyn | Ty::Function(..) | Ty::Package(_) => None,
            Ty::Static(c) => self.find_static(*c, name).map(|(_, f)| f.clone()),
            Ty::Class(c) => self.find_field(*c, name).cloned(),
        }
    }

    /// Any field access is allowed on these (the class itself must be `dynamic`; being a
    /// subclass of a dynamic class is not enough, as in MTASC).
    pub fn is_dynamic(&self, t: &Ty) -> bool {
        match t {
            Ty::Dyn | Ty::Function(..) | Ty::Package(_) => true,
            Ty::Void => false,
            Ty::Static(c) | Ty::Class(c) => self.list[*c].dynamic,
        }
    }

    /// MTASC's printing of a type in messages.
    pub fn show(&self, t: &Ty) -> String {
        match t {
            Ty::Void => "Void".to_string(),
            Ty::Dyn => "Any".to_string(),
            Ty::Class(c) => self.path(*c).dotted(),
            Ty::Static(c) => format!("#{}", self.path(*c).dotted()),
            Ty::Function(args, ret) => {
                let args: Vec<String> = args.iter().map(|a| self.show(a)).collect();
                format!("function ({}) : {}", args.join(", "), self.show(ret))
            }
            Ty::Package(p) => p.join("."),
        }
    }

    /// MTASC's `unify ta tb`: a value of type `ta` may be used where `tb` is expected.
    /// On failure, the message `ta should be tb`.
    pub fn unify(&self, ta: &Ty, tb: &Ty) -> Result<(), String> {
        let ok = match (ta, tb) {
            (Ty::Dyn, _) | (_, Ty::Dyn) | (Ty::Void, Ty::Void) => true,
            (Ty::Function(a1, r1), Ty::Function(a2, r2)) => {
                for (x, y) in a1.iter().zip(a2.iter()) {
                    self.unify(x, y)?;
                }
                return self.unify(r2, r1);
            }
            (Ty::Class(c1), Ty::Class(c2)) => self.is_subtype(*c1, *c2),
            (Ty::Function(..), Ty::Class(c)) | (Ty::Static(_), Ty::Class(c)) if self.is_root(*c) => true,
            (Ty::Static(_), Ty::Class(c))
            | (Ty::Class(c), Ty::Static(_))
            | (Ty::Class(c), Ty::Function(..))
            | (Ty::Function(..), Ty::Class(c))
                if self.is_function(*c) =>
            {
                true
            }
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            Err(format!("{} should be {}", self.show(ta), self.show(tb)))
        }
    }

    /// The nearest common ancestor of two classes (MTASC's `tcommon` for classes).
    pub fn common_class(&self, a: ClassId, b: ClassId, object: ClassId) -> ClassId {
        let p1 = self.parent(a, b);
        let p2 = self.parent(b, a);
        match (p1, p2) {
            (None, None) => object,
            (Some(x), None) | (None, Some(x)) => x,
            (Some(x), Some(y)) => {
                if self.is_subtype(y, x) {
                    y
                } else {
                    x
                }
            }
        }
    }

    /// The nearest type among `b`, its interfaces and ancestors that `a` is a subtype of.
    fn parent(&self, a: ClassId, b: ClassId) -> Option<ClassId> {
        let mut seen = Vec::new();
        self.parent_walk(a, b, &mut seen)
    }

    fn parent_walk(&self, a: ClassId, b: ClassId, seen: &mut Vec<ClassId>) -> Option<ClassId> {
        if self.is_subtype(a, b) {
            return Some(b);
        }
        if seen.contains(&b) {
            return None;
        }
        seen.push(b);
        let info = &self.list[b];
        for &i in &info.interfaces {
            if let Some(found) = self.parent_walk(a, i, seen) {
                return Some(found);
            }
        }
        info.superclass.and_then(|s| self.parent_walk(a, s, seen))
    }
}
