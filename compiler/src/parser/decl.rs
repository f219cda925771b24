//! The file level (MTASC's `parse_code`): imports, classes and interfaces, their members,
//! parameters, types and `var` lists.

use super::*;

impl Parser<'_> {
    /// MTASC's `parse_code`: imports and classes, in any order and number.
    pub(super) fn module(&mut self) -> PResult<Module> {
        let mut classes = Vec::new();
        let imports = self.top_level(|p| match p.peek() {
            TokenKind::BracketOpen => p.skip_metadata(),
            _ if p.starts_class() => {
                classes.push(p.class_decl()?);
                Ok(())
            }
            _ => Err(p.unexpected()),
        })?;
        let mut classes = classes.into_iter();
        let Some(class) = classes.next() else {
            return Err(Diagnostic::error(Phase::Type, Pos::new(self.file, 0, 0), "Missing class definition"));
        };
        Ok(Module {
            imports,
            class,
            more_classes: classes.collect(),
            bad_escapes: std::mem::take(&mut self.bad_escapes),
            warnings: std::mem::take(&mut self.warnings),
        })
    }

    /// A frame's script: imports and statements in any order, to the end of the file.
    pub(super) fn frame_code(&mut self, len: usize) -> PResult<FrameCode> {
        let mut stmts = Vec::new();
        let imports = self.top_level(|p| {
            if p.starts_class() {
                return Err(Diagnostic::error(
                    Phase::Parse,
                    p.pos(),
                    "Classes may only be defined in external ActionScript 2.0 class scripts",
                ));
            }
            if !p.starts_statement() {
                return Err(p.unexpected());
            }
            stmts.push(p.statement()?);
            Ok(())
        })?;
        Ok(FrameCode { imports, stmts, pos: Pos::new(self.file, len, len), bad_escapes: std::mem::take(&mut self.bad_escapes) })
    }

    /// A file's top level, to its end: stray `;`, `#include` and imports, which a class
    /// file and a frame's script both take, and `item` for anything else; returns the imports.
    fn top_level(&mut self, mut item: impl FnMut(&mut Self) -> PResult<()>) -> PResult<Vec<Import>> {
        let mut imports = Vec::new();
        loop {
            match self.peek() {
                TokenKind::Eof => return Ok(imports),
                TokenKind::Semicolon => {
                    self.bump();
                }
                TokenKind::Sharp => self.skip_include()?,
                TokenKind::Keyword(Keyword::Import) => imports.push(self.import()?),
                _ => item(self)?,
            }
        }
    }

    /// At `class`, `interface`, `intrinsic` or `dynamic`.
    fn starts_class(&self) -> bool {
        matches!(self.peek(), TokenKind::Keyword(Keyword::Interface | Keyword::Class | Keyword::Intrinsic | Keyword::Dynamic))
    }

    /// `[Inspectable(...)]`-style metadata: MTASC skips every token up to the first `]`.
    fn skip_metadata(&mut self) -> PResult<()> {
        self.bump();
        loop {
            match self.peek() {
                TokenKind::BracketClose => {
                    self.bump();
                    return Ok(());
                }
                // MTASC reads on for ever here; end of file is an error instead.
                TokenKind::Eof => return Err(self.unexpected()),
                _ => {
                    self.bump();
                }
            }
        }
    }

    /// `#include "file"`: MTASC accepts and ignores it, and warns unless it names
    /// ComponentVersion.as.
    pub(super) fn skip_include(&mut self) -> PResult<()> {
        let start = self.expect(&TokenKind::Sharp)?;
        match self.peek() {
            TokenKind::Ident(name) if name == "include" => {
                self.bump();
            }
            _ => return Err(self.unexpected()),
        }
        match self.take() {
            (TokenKind::Str(name), end) => {
                if !name.ends_with("ComponentVersion.as") {
                    self.warnings.push(Diagnostic::warning(Phase::Parse, start.union(end), "unsupported #include"));
                }
                Ok(())
            }
            (kind, pos) => Err(Diagnostic::error(Phase::Parse, pos, format!("Unexpected {kind}"))),
        }
    }

    /// `import a.b.C` or `import a.b.*`. Its position is the `import` keyword alone, as in MTASC.
    fn import(&mut self) -> PResult<Import> {
        let pos = self.bump();
        let mut package = Vec::new();
        loop {
            if self.eat(&TokenKind::Binop(BinaryOp::Mul)).is_some() {
                return Ok(Import { package, name: None, pos });
            }
            let (name, _) = self.expect_name()?;
            if self.eat(&TokenKind::Dot).is_none() {
                return Ok(Import { package, name: Some(name), pos });
            }
            package.push(name);
        }
    }

    fn class_decl(&mut self) -> PResult<ClassDecl> {
        if self.is_keyword(Keyword::Interface) {
            let start = self.bump();
            return self.class_rest(start, true, false, false);
        }
        let (mut is_intrinsic, mut is_dynamic) = (false, false);
        loop {
            if self.eat_keyword(Keyword::Intrinsic).is_some() {
                is_intrinsic = true;
            } else if self.eat_keyword(Keyword::Dynamic).is_some() {
                is_dynamic = true;
            } else {
                break;
            }
        }
        let start = self.expect(&TokenKind::Keyword(Keyword::Class))?;
        self.class_rest(start, false, is_intrinsic, is_dynamic)
    }

    /// Everything after `class`/`interface`; the position runs from that keyword to `}`.
    fn class_rest(&mut self, start: Pos, is_interface: bool, is_intrinsic: bool, is_dynamic: bool) -> PResult<ClassDecl> {
        let path = self.type_ref()?;
        let (extends, implements) = self.heritage()?;
        let open = self.expect(&TokenKind::BraceOpen)?;
        let without_bodies = is_interface || is_intrinsic;
        let (members, end) = self.class_body(without_bodies, is_intrinsic)?;
        Ok(ClassDecl {
            path: path.path,
            is_interface,
            is_intrinsic,
            is_dynamic,
            extends,
            implements,
            members,
            pos: start.union(end),
            name_pos: path.pos,
            body_pos: open.union(end),
        })
    }

    /// `extends A implements B, C`, in any order and any number.
    fn heritage(&mut self) -> PResult<(Vec<TypeRef>, Vec<TypeRef>)> {
        let (mut extends, mut implements) = (Vec::new(), Vec::new());
        loop {
            if self.eat_keyword(Keyword::Extends).is_some() {
                extends.push(self.type_ref()?);
            } else if self.eat_keyword(Keyword::Implements).is_some() {
                implements.push(self.type_ref()?);
                while self.eat(&TokenKind::Comma).is_some() {
                    implements.push(self.type_ref()?);
                }
            } else {
                return Ok((extends, implements));
            }
        }
    }

    /// Members up to the closing brace, whose position is returned.
    fn class_body(&mut self, without_bodies: bool, keyword_names: bool) -> PResult<(Vec<Member>, Pos)> {
        let mut members = Vec::new();
        loop {
            match self.peek() {
                TokenKind::BraceClose => return Ok((members, self.bump())),
                TokenKind::Semicolon => {
                    self.bump();
                }
                TokenKind::BracketOpen => self.skip_metadata()?,
                TokenKind::Sharp => self.skip_include()?,
                _ => self.member(without_bodies, keyword_names, &mut members)?,
            }
        }
    }

    /// `static`, `public`, `private` in any order, each at most once.
    fn member_flags(&mut self) -> (bool, Option<Visibility>) {
        let (mut is_static, mut visibility) = (false, None);
        loop {
            if !is_static && self.eat_keyword(Keyword::Static).is_some() {
                is_static = true;
            } else if visibility.is_none() && self.eat_keyword(Keyword::Public).is_some() {
                visibility = Some(Visibility::Public);
            } else if visibility.is_none() && self.eat_keyword(Keyword::Private).is_some() {
                visibility = Some(Visibility::Private);
            } else {
                return (is_static, visibility);
            }
        }
    }

    fn member(&mut self, without_bodies: bool, keyword_names: bool, members: &mut Vec<Member>) -> PResult<()> {
        let (is_static, visibility) = self.member_flags();
        let visibility = visibility.unwrap_or_default();
        if let Some(var_pos) = self.eat_keyword(Keyword::Var) {
            for decl in self.var_decls(var_pos)? {
                members.push(Member::Var(VarMember {
                    name: decl.name,
                    ty: decl.ty,
                    init: decl.init,
                    is_static,
                    visibility,
                    pos: decl.pos,
                }));
            }
            return Ok(());
        }
        let start = self.expect(&TokenKind::Keyword(Keyword::Function))?;
        let (name, kind) = self.method_name(keyword_names)?;
        self.expect(&TokenKind::ParenOpen)?;
        let (params, close) = self.params()?;
        let ret = self.type_option()?;
        let body = if without_bodies { None } else { Some(self.body_block()?) };
        let end = body.as_ref().map(|b| b.pos).or(ret.as_ref().map(|t| t.pos)).unwrap_or(close);
        let func = Function { name: Some(name.clone()), params, ret, body, pos: start.union(end) };
        // MTASC positions a method from `function` to the closing parenthesis.
        let pos = start.union(close);
        members.push(Member::Function(FunctionMember { name, kind, is_static, visibility, func, pos }));
        Ok(())
    }

    /// `name`, `get name`, `set name`; a method may be called `get` or `set` itself.
    /// Intrinsic classes (MTASC: TopLevel.as) may also use keywords such as `typeof`.
    fn method_name(&mut self, keyword_names: bool) -> PResult<(String, AccessorKind)> {
        if let TokenKind::Keyword(k) = self.peek() {
            if keyword_names {
                let name = k.as_str().to_string();
                self.bump();
                return Ok((name, AccessorKind::Normal));
            }
        }
        let (name, _) = self.expect_name()?;
        let kind = match name.as_str() {
            "get" => AccessorKind::Getter,
            "set" => AccessorKind::Setter,
            _ => return Ok((name, AccessorKind::Normal)),
        };
        if matches!(self.peek(), TokenKind::Ident(_)) {
            let (real, _) = self.expect_ident()?;
            return Ok((real, kind));
        }
        Ok((name, AccessorKind::Normal))
    }

    /// Parameters after `(`, through `)`, whose position is returned too.
    pub(super) fn params(&mut self) -> PResult<(Vec<Param>, Pos)> {
        self.comma_list(&TokenKind::ParenClose, |p| {
            let (name, name_pos) = p.expect_name()?;
            let ty = p.type_option()?;
            let pos = ty.as_ref().map_or(name_pos, |t| name_pos.union(t.pos));
            Ok(Param { name, ty, pos })
        })
    }

    pub(super) fn type_option(&mut self) -> PResult<Option<TypeRef>> {
        if self.eat(&TokenKind::Colon).is_none() {
            return Ok(None);
        }
        self.type_ref().map(Some)
    }

    /// A dotted name: `Number`, `flash.geom.Point`.
    fn type_ref(&mut self) -> PResult<TypeRef> {
        let (first, mut pos) = self.expect_name()?;
        let mut parts = vec![first];
        while self.eat(&TokenKind::Dot).is_some() {
            let (name, p) = self.expect_name()?;
            parts.push(name);
            pos = pos.union(p);
        }
        let name = parts.pop().unwrap_or_default();
        Ok(TypeRef { path: TypePath { package: parts, name }, pos })
    }

    /// Declarators after `var` (at `var_pos`): `a:Number = 1, b`. MTASC also accepts none
    /// at all, and a trailing comma. Every declarator gets the statement's position,
    /// MTASC's: `var` to the last name.
    pub(super) fn var_decls(&mut self, var_pos: Pos) -> PResult<Vec<VarDecl>> {
        let mut decls = Vec::new();
        let mut head = var_pos;
        while matches!(self.peek(), TokenKind::Ident(_)) {
            let (name, name_pos) = self.expect_ident()?;
            head = var_pos.union(name_pos);
            let ty = self.type_option()?;
            let init = if self.eat(&TokenKind::Assign(None)).is_some() { Some(self.expr()?) } else { None };
            decls.push(VarDecl { name, ty, init, pos: head });
            if self.eat(&TokenKind::Comma).is_none() {
                break;
            }
        }
        for d in &mut decls {
            d.pos = head;
        }
        Ok(decls)
    }
}
