//! The VS Code extension's key functions, for the language server's hover.

/// (name, declaration, what it holds).
pub(super) const WORDS: &[(&str, &str, &str)] = &[
    (
        "isKeyDown",
        "bool isKeyDown(int key)",
        "the key is held (#iKeyboard)",
    ),
    (
        "isKeyPressed",
        "bool isKeyPressed(int key)",
        "the key went down this frame (#iKeyboard)",
    ),
    (
        "isKeyToggled",
        "bool isKeyToggled(int key)",
        "an odd number of presses so far (#iKeyboard)",
    ),
    (
        "isKeyReleased",
        "bool isKeyReleased(int key)",
        "the key went up this frame (#iKeyboard)",
    ),
];
