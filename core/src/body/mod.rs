//! Bodies: free rigid bodies (6 DOF) and linear flexible bodies (constant M, C, K, G).

pub mod flexible;
pub mod rigid;

pub use flexible::{FlexNode, FlexibleBody, NODE_DOFS, SpinningInertia};
pub use rigid::{RIGID_STATE_LEN, RigidBody};
