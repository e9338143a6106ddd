//! The tokenizer: numbers (with exponent and imaginary suffix), names, operators
//! (arithmetic, comparisons, `&&`, `||`), parentheses and commas, each with its 1-based
//! character position.

use crate::error::Error;
use crate::expr::CmpOp;
use crate::limits::MAX_LITERAL_EXPONENT;

/// What a token is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// A decimal literal; `imag` when written with an `i` suffix (`4i`).
    Num {
        imag: bool,
    },
    /// A name: constant, variable, function.
    Name,
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    LParen,
    RParen,
    /// `,` between the arguments of `min`, `max` and `if`.
    Comma,
    /// A comparison `<`, `<=`, `>`, `>=`, `==`, `!=`.
    Cmp(CmpOp),
    /// `&&`
    And,
    /// `||`
    Or,
    /// After the last token.
    End,
}

impl Kind {
    /// Whether a value can start with this token.
    pub(crate) fn starts_value(self) -> bool {
        matches!(self, Kind::Num { .. } | Kind::Name | Kind::LParen)
    }
}

/// One token.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Tok {
    pub kind: Kind,
    /// 1-based character position of the first character.
    pub pos: usize,
    /// The text (a literal without its `i` suffix; a name; an operator).
    pub text: String,
}

impl Tok {
    /// The text as shown in messages: at most 24 characters, then `…`.
    pub(crate) fn shown(&self) -> String {
        shorten(&self.text, self.kind)
    }
}

fn shorten(text: &str, kind: Kind) -> String {
    let imag = if matches!(kind, Kind::Num { imag: true }) {
        "i"
    } else {
        ""
    };
    let n = text.chars().count();
    if n <= 24 {
        format!("{text}{imag}")
    } else {
        let head: String = text.chars().take(20).collect();
        format!("{head}…{imag}")
    }
}

fn is_ident_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_'
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

fn hint_for(c: char) -> &'static str {
    match c {
        'π' => "; write pi",
        '×' | '·' | '⋅' => "; write * for multiplication",
        '−' | '–' | '—' => "; write - for minus",
        '÷' => "; write / for division",
        '=' => "; write == to compare",
        '!' => "; write != for 'not equal' (there is no other use of !)",
        '&' => "; write && for 'and'",
        '|' => "; write || for 'or', and abs(x) for |x|",
        '≤' => "; write <=",
        '≥' => "; write >=",
        '≠' => "; write !=",
        '[' | ']' | '{' | '}' => "; only ( and ) group",
        _ => "",
    }
}

/// Splits `src` into tokens; the last one is [`Kind::End`].
pub(crate) fn lex(src: &str) -> Result<Vec<Tok>, Error> {
    let chars: Vec<char> = src.chars().collect();
    let n = chars.len();
    let mut toks = Vec::new();
    let mut i = 0;
    let digits = |mut j: usize| {
        while j < n && chars[j].is_ascii_digit() {
            j += 1;
        }
        j
    };
    while i < n {
        let c = chars[i];
        let pos = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        let next = chars.get(i + 1).copied();
        let double = match (c, next) {
            ('<', Some('=')) => Some(Kind::Cmp(CmpOp::Le)),
            ('>', Some('=')) => Some(Kind::Cmp(CmpOp::Ge)),
            ('=', Some('=')) => Some(Kind::Cmp(CmpOp::Eq)),
            ('!', Some('=')) => Some(Kind::Cmp(CmpOp::Ne)),
            ('&', Some('&')) => Some(Kind::And),
            ('|', Some('|')) => Some(Kind::Or),
            _ => None,
        };
        if let Some(kind) = double {
            toks.push(Tok {
                kind,
                pos,
                text: chars[i..i + 2].iter().collect(),
            });
            i += 2;
            continue;
        }
        let single = match c {
            ',' => Some(Kind::Comma),
            '<' => Some(Kind::Cmp(CmpOp::Lt)),
            '>' => Some(Kind::Cmp(CmpOp::Gt)),
            '+' => Some(Kind::Plus),
            '-' => Some(Kind::Minus),
            '*' => Some(Kind::Star),
            '/' => Some(Kind::Slash),
            '^' => Some(Kind::Caret),
            '(' => Some(Kind::LParen),
            ')' => Some(Kind::RParen),
            _ => None,
        };
        if let Some(kind) = single {
            toks.push(Tok {
                kind,
                pos,
                text: c.to_string(),
            });
            i += 1;
            continue;
        }
        if c.is_ascii_digit() || c == '.' {
            let start = i;
            let int_end = digits(i);
            let mut j = int_end;
            let mut count = int_end - i;
            if j < n && chars[j] == '.' {
                let frac_end = digits(j + 1);
                count += frac_end - (j + 1);
                j = frac_end;
            }
            if count == 0 {
                return Err(Error::UnexpectedChar {
                    ch: '.',
                    pos,
                    hint: "; a number needs a digit (0.5, .5 or 5.)",
                });
            }
            // An exponent only when digits follow, so that `2e` stays `2` and the name `e`.
            if j < n && (chars[j] == 'e' || chars[j] == 'E') {
                let mut k = j + 1;
                if k < n && (chars[k] == '+' || chars[k] == '-') {
                    k += 1;
                }
                let exp_end = digits(k);
                if exp_end > k {
                    let magnitude = chars[k..exp_end].iter().try_fold(0u64, |acc, d| {
                        let v = acc * 10 + u64::from(d.to_digit(10).unwrap_or(0));
                        (v <= u64::from(MAX_LITERAL_EXPONENT)).then_some(v)
                    });
                    if magnitude.is_none() {
                        let literal: String = chars[start..exp_end].iter().collect();
                        return Err(Error::ExponentTooLarge {
                            literal: shorten(&literal, Kind::Num { imag: false }),
                            max: MAX_LITERAL_EXPONENT,
                        });
                    }
                    j = exp_end;
                }
            }
            let text: String = chars[start..j].iter().collect();
            let imag = j < n && chars[j] == 'i' && !(j + 1 < n && is_ident(chars[j + 1]));
            if imag {
                j += 1;
            }
            toks.push(Tok {
                kind: Kind::Num { imag },
                pos,
                text,
            });
            i = j;
            continue;
        }
        if is_ident_start(c) {
            let start = i;
            while i < n && is_ident(chars[i]) {
                i += 1;
            }
            toks.push(Tok {
                kind: Kind::Name,
                pos,
                text: chars[start..i].iter().collect(),
            });
            continue;
        }
        return Err(Error::UnexpectedChar {
            ch: c,
            pos,
            hint: hint_for(c),
        });
    }
    toks.push(Tok {
        kind: Kind::End,
        pos: n + 1,
        text: String::new(),
    });
    Ok(toks)
}

/// Whether `s` is a plain decimal literal with an optional sign: `[+-]?(d+(.d*)?|.d+)([eE][+-]?d+)?`
/// with an exponent within the literal limit. Such text is read by `str::parse::<f64>`
/// (correctly rounded) without building a tree.
pub(crate) fn is_plain_decimal(s: &str) -> bool {
    let b = s.as_bytes();
    let n = b.len();
    let mut i = 0;
    if i < n && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let int_start = i;
    while i < n && b[i].is_ascii_digit() {
        i += 1;
    }
    let mut count = i - int_start;
    if i < n && b[i] == b'.' {
        i += 1;
        let f = i;
        while i < n && b[i].is_ascii_digit() {
            i += 1;
        }
        count += i - f;
    }
    if count == 0 {
        return false;
    }
    if i < n && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < n && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        let e = i;
        let mut v: u64 = 0;
        while i < n && b[i].is_ascii_digit() {
            v = v.saturating_mul(10).saturating_add(u64::from(b[i] - b'0'));
            i += 1;
        }
        if i == e || v > u64::from(MAX_LITERAL_EXPONENT) {
            return false;
        }
    }
    i == n
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(s: &str) -> Vec<(Kind, String)> {
        lex(s)
            .expect("lexes")
            .into_iter()
            .map(|t| (t.kind, t.text))
            .collect()
    }

    #[test]
    fn exponent_needs_digits() {
        assert_eq!(kinds("1e3")[0], (Kind::Num { imag: false }, "1e3".into()));
        assert_eq!(kinds("2.5E-4")[0].1, "2.5E-4");
        let k = kinds("2e");
        assert_eq!(k[0].1, "2");
        assert_eq!(k[1], (Kind::Name, "e".into()));
        let k = kinds("2e+");
        assert_eq!(k[1], (Kind::Name, "e".into()));
        assert_eq!(k[2].0, Kind::Plus);
    }

    #[test]
    fn imaginary_suffix_only_at_the_end_of_a_literal() {
        assert_eq!(kinds("4i")[0], (Kind::Num { imag: true }, "4".into()));
        assert_eq!(kinds("1e-3i")[0], (Kind::Num { imag: true }, "1e-3".into()));
        let k = kinds("2in");
        assert_eq!(k[0], (Kind::Num { imag: false }, "2".into()));
        assert_eq!(k[1], (Kind::Name, "in".into()));
    }

    #[test]
    fn positions_count_characters() {
        let t = lex("π+t").expect_err("π is not allowed");
        assert!(matches!(
            t,
            Error::UnexpectedChar {
                ch: 'π',
                pos: 1,
                ..
            }
        ));
        let t = lex("ä + #").expect_err("bad");
        assert!(matches!(
            t,
            Error::UnexpectedChar {
                ch: 'ä',
                pos: 1,
                ..
            }
        ));
        let toks = lex("ab + #x").expect_err("bad");
        assert!(matches!(
            toks,
            Error::UnexpectedChar {
                ch: '#',
                pos: 6,
                ..
            }
        ));
    }

    #[test]
    fn plain_decimals() {
        for s in ["1", "-1", "+2.5", ".5", "5.", "1e3", "2.5E-4", "-1e+300"] {
            assert!(is_plain_decimal(s), "{s}");
        }
        for s in [
            "", "-", ".", "1e", "e3", "inf", "nan", "1e-", "1 ", "--1", "1e999999",
        ] {
            assert!(!is_plain_decimal(s), "{s}");
        }
    }
}
