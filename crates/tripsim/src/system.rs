//! The physical system a calculation reads, as borrowed parts: the well, the string in it
//! and the mud ([`Wellbore`], all the steady calculators need), and with them the rig, the
//! contacts, the losses and the hoist input ([`DrillingSystem`], what the dynamic models
//! are built from). The parts are the physics value types of their own modules; a
//! validated scenario lends them out (`Scenario::system`, `Scenario::wellbore`).

use crate::damping::Damping;
use crate::friction::WellboreFriction;
use crate::geometry::{DrillString, Well};
use crate::hoisting::{HoistInput, Rig};
use crate::mud::Mud;

/// The well, the string in it and the mud: all the steady calculators (surge and swab,
/// the trip-speed envelope, gel breaking) read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wellbore<'a> {
    pub well: &'a Well,
    pub string: &'a DrillString,
    pub mud: &'a Mud,
}

impl Wellbore<'_> {
    /// Total length of the BHA.
    pub fn bha_length_m(&self) -> f64 {
        self.string.bha_length_m()
    }

    /// Length of drill pipe: from the surface down to the top of the BHA.
    pub fn pipe_length_m(&self) -> f64 {
        self.well.bit_depth_m - self.bha_length_m()
    }
}

/// The rig, the well, the string in it, the mud, the contacts, the losses and what drives
/// the platform: everything the two-mass model and the finite-element string are built
/// from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrillingSystem<'a> {
    pub well: &'a Well,
    pub string: &'a DrillString,
    pub mud: &'a Mud,
    pub rig: &'a Rig,
    pub friction: &'a WellboreFriction,
    pub damping: &'a Damping,
    pub hoist: &'a HoistInput,
}

impl<'a> DrillingSystem<'a> {
    /// The well, string and mud.
    pub fn wellbore(&self) -> Wellbore<'a> {
        Wellbore {
            well: self.well,
            string: self.string,
            mud: self.mud,
        }
    }

    /// Total length of the BHA.
    pub fn bha_length_m(&self) -> f64 {
        self.string.bha_length_m()
    }

    /// Length of drill pipe: from the surface down to the top of the BHA.
    pub fn pipe_length_m(&self) -> f64 {
        self.well.bit_depth_m - self.bha_length_m()
    }
}
