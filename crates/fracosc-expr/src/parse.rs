//! The recursive-descent parser. Its recursion is bounded by the depth limit, which is
//! checked before each level is entered (parentheses are also checked in one loop before
//! parsing starts), so no input can overflow the stack.
//!
//! ```text
//! expr    := and ('||' and)*
//! and     := compare ('&&' compare)*
//! compare := sum (('<' | '<=' | '>' | '>=' | '==' | '!=') sum)?   no chains: 1 < t < 2 is refused
//! sum     := product (('+' | '-') product)*
//! product := signed (('*' | '/') signed)*
//! signed  := ('+' | '-') signed | power
//! power   := atom ('^' signed)?            right associative: 2^3^2 = 2^9
//! atom    := number | number'i' | name | function '(' expr (',' expr)* ')' | '(' expr ')'
//! ```
//! So unary minus binds looser than `^` (`-t^2 = -(t^2)`) and tighter than `*` and `/`;
//! an exponent may carry its own sign (`2^-1`); comparisons bind looser than `+` and `-`
//! (`t-1 < 2*t` compares `t-1` with `2*t`), `&&` looser than comparisons, `||` loosest.
//! The functions take a fixed number of arguments: `min`, `max` two, `if` three, the others
//! one.

use crate::error::Error;
use crate::expr::{Expr, Func, Node, Syntax};

/// The hint for a comma where no list of arguments is open.
const COMMA_HINT: &str =
    "; one value is expected here (lists are separated by the flag, not inside a value)";

/// A function of the grammar and its number of arguments.
#[derive(Debug, Clone, Copy)]
enum Callee {
    Unary(Func),
    Min,
    Max,
    If,
}

impl Callee {
    fn from_name(name: &str) -> Option<Callee> {
        match name {
            "min" => Some(Callee::Min),
            "max" => Some(Callee::Max),
            "if" => Some(Callee::If),
            _ => Func::from_name(name).map(Callee::Unary),
        }
    }

    fn arity(self) -> usize {
        match self {
            Callee::Unary(_) => 1,
            Callee::Min | Callee::Max => 2,
            Callee::If => 3,
        }
    }
}
use crate::lex::{Kind, Tok, lex};
use crate::limits::Limits;

struct Parser {
    toks: Vec<Tok>,
    pos: usize,
    depth: usize,
    nodes: Vec<Node>,
    syntax: Syntax,
    limits: Limits,
}

/// Parses `src` under `syntax` with `limits`.
pub(crate) fn parse(src: &str, syntax: Syntax, limits: &Limits) -> Result<Expr, Error> {
    let len = src.chars().count();
    if len > limits.max_len {
        return Err(Error::TooLong {
            len,
            max: limits.max_len,
        });
    }
    let toks = lex(src)?;
    if toks.len() == 1 {
        return Err(Error::Empty);
    }
    check_parens(&toks, limits.max_depth)?;
    let mut p = Parser {
        toks,
        pos: 0,
        depth: 0,
        nodes: Vec::new(),
        syntax,
        limits: *limits,
    };
    p.expr()?;
    let t = p.peek();
    match t.kind {
        Kind::End => Expr::from_nodes(p.nodes),
        Kind::RParen => Err(Error::Unbalanced {
            pos: t.pos,
            what: "')' has no matching '('",
        }),
        Kind::Comma => Err(Error::UnexpectedChar {
            ch: ',',
            pos: t.pos,
            hint: COMMA_HINT,
        }),
        _ => Err(Error::UnexpectedToken {
            token: t.shown(),
            pos: t.pos,
        }),
    }
}

/// One loop over the tokens: every `(` closed, every `)` opened, depth within the limit.
fn check_parens(toks: &[Tok], max_depth: usize) -> Result<(), Error> {
    let mut open: Vec<usize> = Vec::new();
    for t in toks {
        match t.kind {
            Kind::LParen => {
                open.push(t.pos);
                if open.len() > max_depth {
                    return Err(Error::TooDeep {
                        pos: t.pos,
                        max: max_depth,
                    });
                }
            }
            Kind::RParen if open.pop().is_none() => {
                return Err(Error::Unbalanced {
                    pos: t.pos,
                    what: "')' has no matching '('",
                });
            }
            _ => {}
        }
    }
    match open.last() {
        Some(&pos) => Err(Error::Unbalanced {
            pos,
            what: "'(' is never closed",
        }),
        None => Ok(()),
    }
}

impl Parser {
    fn peek(&self) -> &Tok {
        &self.toks[self.pos.min(self.toks.len() - 1)]
    }

    fn bump(&mut self) -> Tok {
        let t = self.peek().clone();
        if self.pos < self.toks.len() - 1 {
            self.pos += 1;
        }
        t
    }

    fn push(&mut self, node: Node) -> Result<usize, Error> {
        if self.nodes.len() >= self.limits.max_nodes {
            return Err(Error::TooManyNodes {
                max: self.limits.max_nodes,
            });
        }
        self.nodes.push(node);
        Ok(self.nodes.len() - 1)
    }

    fn enter(&mut self, pos: usize) -> Result<(), Error> {
        self.depth += 1;
        if self.depth > self.limits.max_depth {
            return Err(Error::TooDeep {
                pos,
                max: self.limits.max_depth,
            });
        }
        Ok(())
    }

    fn leave(&mut self) {
        self.depth -= 1;
    }

    fn expr(&mut self) -> Result<usize, Error> {
        let mut lhs = self.and()?;
        while self.peek().kind == Kind::Or {
            self.bump();
            let rhs = self.and()?;
            lhs = self.push(Node::Or(lhs, rhs))?;
        }
        Ok(lhs)
    }

    fn and(&mut self) -> Result<usize, Error> {
        let mut lhs = self.compare()?;
        while self.peek().kind == Kind::And {
            self.bump();
            let rhs = self.compare()?;
            lhs = self.push(Node::And(lhs, rhs))?;
        }
        Ok(lhs)
    }

    fn compare(&mut self) -> Result<usize, Error> {
        let lhs = self.sum()?;
        let Kind::Cmp(op) = self.peek().kind else {
            return Ok(lhs);
        };
        self.bump();
        let rhs = self.sum()?;
        let next = self.peek();
        if let Kind::Cmp(_) = next.kind {
            return Err(Error::ChainedComparison {
                op: next.text.clone(),
                pos: next.pos,
            });
        }
        self.push(Node::Cmp(op, lhs, rhs))
    }

    fn sum(&mut self) -> Result<usize, Error> {
        let mut lhs = self.product()?;
        loop {
            let kind = self.peek().kind;
            if !matches!(kind, Kind::Plus | Kind::Minus) {
                return Ok(lhs);
            }
            self.bump();
            let rhs = self.product()?;
            lhs = self.push(if kind == Kind::Plus {
                Node::Add(lhs, rhs)
            } else {
                Node::Sub(lhs, rhs)
            })?;
        }
    }

    fn product(&mut self) -> Result<usize, Error> {
        let mut lhs = self.signed()?;
        loop {
            let kind = self.peek().kind;
            if !matches!(kind, Kind::Star | Kind::Slash) {
                return Ok(lhs);
            }
            self.bump();
            let next = self.peek();
            if kind == Kind::Slash && next.kind == (Kind::Num { imag: true }) {
                return Err(Error::AmbiguousImaginary {
                    literal: next.shown(),
                    number: next.text.chars().take(24).collect(),
                    pos: next.pos,
                });
            }
            let rhs = self.signed()?;
            lhs = self.push(if kind == Kind::Star {
                Node::Mul(lhs, rhs)
            } else {
                Node::Div(lhs, rhs)
            })?;
        }
    }

    fn signed(&mut self) -> Result<usize, Error> {
        let t = self.peek().clone();
        match t.kind {
            Kind::Minus | Kind::Plus => {
                self.bump();
                self.enter(t.pos)?;
                let inner = self.signed()?;
                self.leave();
                if t.kind == Kind::Minus {
                    self.push(Node::Neg(inner))
                } else {
                    Ok(inner)
                }
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<usize, Error> {
        let base = self.atom()?;
        self.no_value_follows()?;
        let t = self.peek().clone();
        if t.kind != Kind::Caret {
            return Ok(base);
        }
        self.bump();
        self.enter(t.pos)?;
        let exponent = self.signed()?;
        self.leave();
        self.push(Node::Pow(base, exponent))
    }

    /// After a complete value, another value may not follow directly (`2t`, `(1)(2)`). A
    /// name that is not allowed at all is reported as such (`4j`: unknown name 'j').
    fn no_value_follows(&self) -> Result<(), Error> {
        let next = self.peek();
        if next.kind == Kind::Name {
            self.check_name(next)?;
        }
        if next.kind.starts_value() {
            let prev = &self.toks[self.pos - 1];
            return Err(Error::MissingOperator {
                left: prev.shown(),
                right: next.shown(),
                pos: next.pos,
            });
        }
        Ok(())
    }

    /// The error for a token that cannot start a value.
    fn not_a_value(&self, t: &Tok) -> Error {
        let prev = self.pos.checked_sub(1).map(|i| &self.toks[i]);
        match (prev.map(|p| p.kind), t.kind) {
            (Some(Kind::LParen), Kind::RParen) => Error::EmptyParens {
                pos: prev.map_or(t.pos, |p| p.pos),
            },
            (Some(Kind::Star), Kind::Star) => Error::DoubleStar { pos: t.pos },
            (
                Some(
                    Kind::Plus
                    | Kind::Minus
                    | Kind::Star
                    | Kind::Slash
                    | Kind::Caret
                    | Kind::Comma
                    | Kind::Cmp(_)
                    | Kind::And
                    | Kind::Or,
                ),
                _,
            ) => {
                let p = prev.map_or(t.pos, |p| p.pos);
                Error::MissingOperand {
                    op: prev.map(|p| p.text.clone()).unwrap_or_default(),
                    pos: p,
                    found: if t.kind == Kind::End {
                        "the end".to_string()
                    } else {
                        format!("'{}'", t.shown())
                    },
                }
            }
            (_, Kind::End) => Error::Empty,
            _ => Error::UnexpectedToken {
                token: t.shown(),
                pos: t.pos,
            },
        }
    }

    fn atom(&mut self) -> Result<usize, Error> {
        let t = self.peek().clone();
        match t.kind {
            Kind::Num { imag } => {
                self.bump();
                if imag && !self.syntax.allows_complex() {
                    return Err(Error::ImaginaryNotAllowed {
                        literal: t.shown(),
                        pos: t.pos,
                    });
                }
                let value = t.text.parse::<f64>().map_err(|_| Error::UnexpectedToken {
                    token: t.shown(),
                    pos: t.pos,
                })?;
                let lit = self.push(Node::Lit {
                    text: t.text.into_boxed_str(),
                    value,
                })?;
                if imag {
                    let i = self.push(Node::I)?;
                    self.push(Node::Mul(lit, i))
                } else {
                    Ok(lit)
                }
            }
            Kind::LParen => {
                self.bump();
                self.enter(t.pos)?;
                if self.peek().kind == Kind::RParen {
                    return Err(Error::EmptyParens { pos: t.pos });
                }
                let inner = self.expr()?;
                self.close(&t)?;
                self.leave();
                Ok(inner)
            }
            Kind::Name => {
                self.bump();
                self.name(t)
            }
            _ => Err(self.not_a_value(&t)),
        }
    }

    fn close(&mut self, open: &Tok) -> Result<(), Error> {
        let t = self.peek().clone();
        match t.kind {
            Kind::RParen => {
                self.bump();
                Ok(())
            }
            Kind::End => Err(Error::Unbalanced {
                pos: open.pos,
                what: "'(' is never closed",
            }),
            Kind::Comma => Err(Error::UnexpectedChar {
                ch: ',',
                pos: t.pos,
                hint: "; a comma separates the arguments of min, max and if only",
            }),
            _ => Err(Error::UnexpectedToken {
                token: t.shown(),
                pos: t.pos,
            }),
        }
    }

    /// The error for a name that is not allowed under this syntax, if it is not.
    fn check_name(&self, t: &Tok) -> Result<(), Error> {
        let name = t.text.as_str();
        let known = matches!(name, "pi" | "e")
            || (name == "t" && self.syntax.allows_variable())
            || Callee::from_name(name).is_some();
        if known {
            return Ok(());
        }
        if name == "i" {
            if self.syntax.allows_complex() {
                return Ok(());
            }
            return Err(Error::ImaginaryNotAllowed {
                literal: "i".into(),
                pos: t.pos,
            });
        }
        let lower = name.to_ascii_lowercase();
        if matches!(lower.as_str(), "inf" | "infinity" | "nan") {
            return Err(Error::NonFiniteName {
                name: name.to_string(),
            });
        }
        Err(Error::UnknownName {
            name: t.shown(),
            pos: t.pos,
            allowed: self.syntax.allowed(),
        })
    }

    fn name(&mut self, t: Tok) -> Result<usize, Error> {
        self.check_name(&t)?;
        let name = t.text.as_str();
        match name {
            "pi" => return self.push(Node::Pi),
            "e" => return self.push(Node::E),
            "t" => return self.push(Node::T),
            "i" => return self.push(Node::I),
            _ => {}
        }
        if let Some(callee) = Callee::from_name(name) {
            let open = self.peek().clone();
            if open.kind != Kind::LParen {
                return Err(Error::FunctionWithoutParens {
                    name: name.to_string(),
                    pos: t.pos,
                });
            }
            self.bump();
            self.enter(open.pos)?;
            let mut args = Vec::with_capacity(callee.arity());
            if self.peek().kind == Kind::RParen {
                if callee.arity() == 1 {
                    return Err(Error::EmptyParens { pos: open.pos });
                }
            } else {
                loop {
                    args.push(self.expr()?);
                    if self.peek().kind != Kind::Comma {
                        break;
                    }
                    self.bump();
                }
            }
            let close = self.peek().clone();
            match close.kind {
                Kind::RParen => {
                    self.bump();
                }
                Kind::End => {
                    return Err(Error::Unbalanced {
                        pos: open.pos,
                        what: "'(' is never closed",
                    });
                }
                _ => {
                    return Err(Error::UnexpectedToken {
                        token: close.shown(),
                        pos: close.pos,
                    });
                }
            }
            self.leave();
            if args.len() != callee.arity() {
                return Err(Error::WrongArgumentCount {
                    name: name.to_string(),
                    expected: callee.arity(),
                    got: args.len(),
                    pos: t.pos,
                });
            }
            let node = match (callee, args.as_slice()) {
                (Callee::Unary(f), &[a]) => Node::Call(f, a),
                (Callee::Min, &[a, b]) => Node::Min(a, b),
                (Callee::Max, &[a, b]) => Node::Max(a, b),
                (Callee::If, &[c, a, b]) => Node::If(c, a, b),
                _ => {
                    return Err(Error::WrongArgumentCount {
                        name: name.to_string(),
                        expected: callee.arity(),
                        got: args.len(),
                        pos: t.pos,
                    });
                }
            };
            return self.push(node);
        }
        Err(Error::UnknownName {
            name: t.shown(),
            pos: t.pos,
            allowed: self.syntax.allowed(),
        })
    }
}
