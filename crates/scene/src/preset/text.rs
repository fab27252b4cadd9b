//! Finding the line a preset error points at.

/// Offset of the last `[` before `offset` that no `]` closes (strings and comments skipped).
pub(super) fn unclosed_bracket(text: &str, offset: usize) -> Option<usize> {
    let mut open: Vec<usize> = Vec::new();
    let mut in_str: Option<char> = None;
    let mut comment = false;
    for (i, c) in text[..offset.min(text.len())].char_indices() {
        match (in_str, c) {
            _ if comment => comment = c != '\n',
            (Some(q), c) if c == q => in_str = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => in_str = Some(c),
            (None, '#') => comment = true,
            (None, '[') => open.push(i),
            (None, ']') => {
                open.pop();
            }
            _ => {}
        }
    }
    // A table header `[name]` closes on its own line; what remains open is an array.
    open.pop()
}

pub(crate) fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rfind('\n').map(|p| offset - p).unwrap_or(offset + 1);
    (line, col)
}

/// Line of the first `key =` in the text (0 when absent).
pub(super) fn key_line(text: &str, key: &str) -> usize {
    text.lines()
        .position(|l| {
            let l = l.trim_start();
            l.strip_prefix(key)
                .is_some_and(|r| r.trim_start().starts_with('='))
        })
        .map(|i| i + 1)
        .unwrap_or(0)
}
