//! Which run a result is: the edited coefficients, the ship file's values, and room for
//! more (a sweep's variant, a saved comparison). Views label and style runs by their
//! identity, never by their colours.

use crate::plot::figures::RunStyle;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RunIdentity {
    /// The edited coefficients.
    Edited,
    /// The ship file's unmodified values, drawn as a ghost behind the edited run.
    FileValues,
}

impl RunIdentity {
    /// Every identity, in the order the runs are drawn and listed.
    pub const ALL: [RunIdentity; 2] = [RunIdentity::Edited, RunIdentity::FileValues];

    /// The name of the run in tables and, for the file's values, in legends.
    pub fn name(self) -> &'static str {
        match self {
            RunIdentity::Edited => "edited",
            RunIdentity::FileValues => "file values",
        }
    }

    /// How the figures draw the run.
    pub fn style(self) -> RunStyle {
        match self {
            RunIdentity::Edited => RunStyle::Series,
            RunIdentity::FileValues => RunStyle::Ghost,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_file_values_are_a_ghost() {
        assert_eq!(RunIdentity::Edited.style(), RunStyle::Series);
        assert_eq!(RunIdentity::FileValues.style(), RunStyle::Ghost);
        assert_eq!(RunIdentity::FileValues.name(), "file values");
    }
}
