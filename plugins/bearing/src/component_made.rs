//! Serde for the elements only a bearing component makes (`ball_bearing_spring`,
//! `ball_race_contact`, `ball_pocket_contact`, `cage_land_contact`, `ball_bearing_quasistatic`;
//! the roller plugin's `roller_bearing_spring` uses it too, naming its own component).
//!
//! The engine's `ForceElement` is a typetag trait, so every element must be serde. These are
//! built already bound from the component's prepared bearing (`Arc`) and its bodies, which a
//! scene table cannot name: they serialise as their tag and name only, and a scene that writes
//! one under `[[element]]` is told to write the bearing component instead.

/// `Serialize` (`{ name }`) and a refusing `Deserialize` for a component-made element with a
/// `name` field; `$what` says which component table makes it (`$component`, default
/// `angular_contact_ball_bearing`).
#[macro_export]
macro_rules! component_made_serde {
    ($ty:ty, $tag:literal, $what:literal) => {
        $crate::component_made_serde!($ty, $tag, "angular_contact_ball_bearing", $what);
    };
    ($ty:ty, $tag:literal, $component:literal, $what:literal) => {
        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                use serde::ser::SerializeStruct;
                let mut st = s.serialize_struct($tag, 1)?;
                st.serialize_field("name", &self.name)?;
                st.end()
            }
        }
        impl<'de> serde::Deserialize<'de> for $ty {
            fn deserialize<D: serde::Deserializer<'de>>(_: D) -> Result<Self, D::Error> {
                Err(serde::de::Error::custom(concat!(
                    "`",
                    $tag,
                    "` is made by an `",
                    $component,
                    "` component ",
                    $what,
                    ", not written by hand: list the bearing under [[component]]"
                )))
            }
        }
    };
}

pub(crate) use component_made_serde;
