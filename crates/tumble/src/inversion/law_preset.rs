//! The scattering laws of the inversion's final fits, as named presets: Lommel-Seeliger in closed
//! form, or Lambert and Hapke rendered on facets after a closed-form search
//! ([`super::InversionOptions::law`]).

use crate::scattering::{HapkeParams, ScatteringLaw};

/// A scattering law of the final fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LawPreset {
    LommelSeeliger,
    Lambert,
    HapkeC,
    HapkeS,
}

impl LawPreset {
    /// The law, with the albedo the fits use (0.1; the magnitudes' zero points absorb it).
    pub fn law(self) -> ScatteringLaw {
        match self {
            LawPreset::LommelSeeliger => ScatteringLaw::LommelSeeliger { w: 0.1 },
            LawPreset::Lambert => ScatteringLaw::Lambert { albedo: 0.1 },
            LawPreset::HapkeC => ScatteringLaw::Hapke(HapkeParams::c_type()),
            LawPreset::HapkeS => ScatteringLaw::Hapke(HapkeParams::s_type()),
        }
    }

    /// Lommel-Seeliger's closed form is the search's own model; the others are rendered on
    /// facets.
    pub fn is_closed_form(self) -> bool {
        self == LawPreset::LommelSeeliger
    }

    /// The law in words, with how it is evaluated.
    pub fn description(self) -> &'static str {
        match self {
            LawPreset::LommelSeeliger => "Lommel-Seeliger (closed form)",
            LawPreset::Lambert => "Lambert (facets, after a closed-form Lommel-Seeliger search)",
            LawPreset::HapkeC => {
                "Hapke C-type (facets, after a closed-form Lommel-Seeliger search)"
            }
            LawPreset::HapkeS => {
                "Hapke S-type (facets, after a closed-form Lommel-Seeliger search)"
            }
        }
    }
}
