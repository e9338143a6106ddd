//! The bad-input contract across commands: unknown commands and flags.

use crate::support::bad;

#[test]
fn unknown_command_and_flag() {
    bad(&["frobnicate"], &["frobnicate"]);
    bad(
        &[
            "ml", "--alpha", "1", "--beta", "1", "--z", "1", "--bogus", "3",
        ],
        &["--bogus"],
    );
    bad(
        &[
            "ml", "--alpha", "1", "--beta", "1", "--z", "1", "--format", "xml",
        ],
        &["xml"],
    );
}
