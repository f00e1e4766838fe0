//! Finite elements of rotors (paper Eq. 33, "Dynamic Model of Elastic Rotor"): Timoshenko shaft
//! elements with shear, rotary inertia, gyroscopics and axial-force stiffness (Nelson 1980;
//! Friswell et al. 2010, ch. 5; matrices as in physics-notes §6), the axial bar, rigid disks,
//! materials, the `shaft` scene component that assembles them into a flexible body, and the
//! rigid-body mass properties of a rotor.

pub mod beam;
pub mod disk;
pub mod mass_properties;
pub mod material;
pub mod shaft;

pub use beam::{BeamElement, ShearModel, shear_coefficient};
pub use disk::Disk;
pub use mass_properties::MassProperties;
pub use material::Material;
pub use shaft::{PlacedDisk, ShaftComponent, ShaftMassSummary};
