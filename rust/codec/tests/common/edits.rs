//! The edits real files carry, each as a function of a chunk's body text (`None` where it does
//! not apply): shared by the salvage tests of every type and the glTF fidelity test.
#![allow(dead_code)]

pub type Mutation = fn(&str) -> Option<String>;

/// Lines ending in a number get blanks in front and behind (`Name` lines excepted: their
/// trailing blanks are part of the name).
pub fn extra_blanks(body: &str) -> Option<String> {
    Some(body.lines().map(|l| if l.ends_with(|c: char| c.is_ascii_digit()) && !l.starts_with("Name") { format!("  {l}  \n") } else { format!("{l}\n") }).collect())
}

pub fn stray_line_after_two(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let k = 2.min(lines.len());
    Some(lines[..k].iter().chain(["; edited by hand"].iter()).chain(lines[k..].iter()).map(|l| format!("{l}\n")).collect())
}

pub fn stray_line_in_the_middle(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let k = lines.len() / 2 + 1;
    Some(lines[..k].iter().chain(["fixed by hand, see readme.txt"].iter()).chain(lines[k..].iter()).map(|l| format!("{l}\n")).collect())
}

/// The longest line of numbers broken in two at its middle blank, as an editor wraps it.
pub fn wrapped_line(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let (i, l) = lines.iter().enumerate().filter(|(_, l)| !l.starts_with("Name") && l.split(' ').filter(|w| !w.is_empty()).count() >= 3 && l.ends_with(|c: char| c.is_ascii_digit())).max_by_key(|(_, l)| l.len())?;
    let blanks: Vec<usize> = l.match_indices(' ').map(|(k, _)| k).collect();
    let cut = blanks[blanks.len() / 2];
    let mut out = lines.clone();
    let (a, b) = l.split_at(cut);
    let joined = format!("{a}\n{}", b.trim_start());
    out[i] = &joined;
    Some(out.iter().map(|l| format!("{l}\n")).collect())
}

/// The first count of the chunk, one more than there are.
pub fn stale_count(body: &str) -> Option<String> {
    for label in ["World Vertices ", "frames ", "Number of parameters: ", "ThumbNailHdrSize ", "Faces "] {
        if let Some(at) = body.find(label) {
            let start = at + label.len();
            let digits = body[start..].chars().take_while(char::is_ascii_digit).count();
            let n: u32 = body[start..start + digits].parse().ok()?;
            return Some(format!("{}{}{}", &body[..start], n + 1, &body[start + digits..]));
        }
    }
    body.contains("RosettaObjStreamSize:04").then(|| body.replace("RosettaObjStreamSize:04", "RosettaObjStreamSize:05"))
}

/// The label that starts the second line (or the first, when the second is numbers), in capitals.
pub fn label_in_capitals(body: &str) -> Option<String> {
    let lines: Vec<&str> = body.lines().collect();
    let k = [1, 0].into_iter().find(|&k| lines.get(k).is_some_and(|l| l.starts_with(|c: char| c.is_ascii_alphabetic())))?;
    let word = lines[k].split([' ', ':']).next()?;
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    out[k] = format!("{}{}", word.to_ascii_uppercase(), &lines[k][word.len()..]);
    Some(out.iter().map(|l| format!("{l}\n")).collect())
}

pub fn missing_quote(body: &str) -> Option<String> {
    let at = body.rfind('"')?;
    Some(format!("{}{}", &body[..at], &body[at + 1..]))
}

pub const MUTATIONS: &[(&str, Mutation)] = &[
    ("extra blanks", extra_blanks),
    ("a stray line after two", stray_line_after_two),
    ("a stray line in the middle", stray_line_in_the_middle),
    ("a wrapped line", wrapped_line),
    ("a stale count", stale_count),
    ("a label in capitals", label_in_capitals),
    ("a missing quote", missing_quote),
];
