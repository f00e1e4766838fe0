//! Broad phase of the ball–pocket check: which balls are close enough to a pocket wall to need
//! the narrow phase (the analytic clearance, film and contact of
//! [`crate::dynamics::pocket`]). Behind a small interface so that the strategy can change:
//!
//! - `brute_force` (default): every ball is tested against its own pocket with one clearance
//!   computation (balls cannot leave their pockets);
//! - `bvh`: a parry3d-f64 bounding-volume hierarchy of the pockets' boxes in the cage frame,
//!   built once; each call queries every ball's box, keeps the pair (ball j, pocket j) only and
//!   applies the same clearance test, so the candidates are those of the brute force (a ball
//!   found outside its own pocket's box, possible only in a diverging run, is kept).
//!
//! A ball is a candidate when its clearance h to the wall is below `reach`: infinite when a film
//! law acts at any clearance (every ball), the composite roughness when only contact acts.
//!
//! Brute force is the default because it is faster, by 4–6× with the contact reach and 30–45×
//! with the infinite one. One call (`candidates_at`) for the Table-2 bearings, measured with
//! `cargo bench --bench bearing -- --quick broad_phase` on the 2-core development machine under
//! load (medians of four runs ranged about ±30 %; the figures are of the quietest run):
//!
//! | balls | reach            | brute force | BVH    |
//! |-------|------------------|-------------|--------|
//! | 12    | σ = 0.1414 µm    | 126 ns      | 603 ns |
//! | 15    | σ = 0.1414 µm    | 150 ns      | 757 ns |
//! | 12    | infinite (film)  | 14 ns       | 438 ns |
//! | 15    | infinite (film)  | 21 ns       | 695 ns |
//!
//! The BVH cannot prune here: every ball lies inside its own pocket's box, so it only adds the
//! tree traversal to the one clearance computation per ball that decides anyway.

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy};
use raceway_core::math::{Quat, Vec3};
use raceway_core::model::Context;
use serde::{Deserialize, Serialize};

/// Broad-phase strategy.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BroadPhase {
    /// One analytic test per ball (default, the faster).
    #[default]
    BruteForce,
    /// parry3d-f64 bounding-volume hierarchy.
    Bvh,
}

/// Candidate finder for the pockets of one cage.
#[derive(Clone, Debug)]
pub struct PocketCandidates {
    kind: BroadPhase,
    centres: Vec<Vec3>,
    tangents: Vec<Vec3>,
    half_clearance: f64,
    half_d: f64,
    reach: f64,
    /// pockets' boxes in the cage frame, leaf j = pocket j (`Bvh` only)
    bvh: Option<Bvh>,
    /// ball centres gathered from the context (reused, no allocation per call)
    positions: Vec<Vec3>,
}

/// A parry vector from a nalgebra one.
#[inline]
fn pv(v: &Vec3) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

impl PocketCandidates {
    /// Pockets at `centres` (cage frame, axes radial), balls of diameter `ball_diameter`,
    /// pocket radial clearance `half_clearance` (C_p/2).
    ///
    /// For `Bvh` the hierarchy is built here over the pockets' boxes: around each pocket centre
    /// a cube of half-size D/2 + C_p/2 + margin (margin C_p/2) holding every position of a ball
    /// inside its pocket (the cylinder of radius (D + C_p)/2 through the cage wall).
    pub fn new(kind: BroadPhase, centres: &[Vec3], ball_diameter: f64, half_clearance: f64) -> Self {
        let tangents = centres
            .iter()
            .map(|c| {
                let r = c.y.hypot(c.z);
                Vec3::new(0.0, -c.z / r, c.y / r)
            })
            .collect();
        let half_d = 0.5 * ball_diameter;
        let bvh = (kind == BroadPhase::Bvh).then(|| {
            let margin = half_clearance;
            let half = half_d + half_clearance + margin;
            let leaves: Vec<Aabb> =
                centres.iter().map(|c| Aabb::from_half_extents(pv(c), Vector::splat(half))).collect();
            Bvh::from_leaves(BvhBuildStrategy::default(), &leaves)
        });
        PocketCandidates {
            kind,
            centres: centres.to_vec(),
            tangents,
            half_clearance,
            half_d,
            reach: f64::INFINITY,
            bvh,
            positions: Vec::with_capacity(centres.len()),
        }
    }

    /// The strategy.
    pub fn kind(&self) -> BroadPhase {
        self.kind
    }

    /// Only balls closer than `reach` to their wall are candidates (infinite: all).
    pub fn set_reach(&mut self, reach: f64) {
        self.reach = reach;
    }

    /// Write the candidate ball indices (positions in `balls`, the rigid-body indices of the
    /// balls in pocket order) into `out`, ascending.
    pub fn candidates(
        &mut self,
        ctx: &Context,
        balls: &[usize],
        cage_rotation: &Quat,
        cage_position: &Vec3,
        out: &mut Vec<usize>,
    ) {
        let mut positions = std::mem::take(&mut self.positions);
        positions.clear();
        positions.extend(balls.iter().map(|&bi| ctx.rigid(bi).position));
        self.candidates_at(&positions, cage_rotation, cage_position, out);
        self.positions = positions;
    }

    /// [`Self::candidates`] from the ball centres (inertial frame, pocket order): ball j is a
    /// candidate when its clearance to pocket j is below the reach.
    pub fn candidates_at(
        &self,
        positions: &[Vec3],
        cage_rotation: &Quat,
        cage_position: &Vec3,
        out: &mut Vec<usize>,
    ) {
        match &self.bvh {
            None => {
                for (j, p) in positions.iter().enumerate() {
                    if self.reach.is_infinite() {
                        out.push(j);
                        continue;
                    }
                    let local = cage_rotation.inverse_transform_vector(&(p - cage_position));
                    if self.near_wall(j, &local) {
                        out.push(j);
                    }
                }
            }
            Some(bvh) => {
                for (j, p) in positions.iter().enumerate() {
                    let local = cage_rotation.inverse_transform_vector(&(p - cage_position));
                    // a ball outside its own pocket's box has left its pocket by more than the
                    // margin (a diverging run): keep it, the narrow phase decides
                    if !Self::in_own_box(bvh, j, &local, self.half_d, self.reach) || self.near_wall(j, &local)
                    {
                        out.push(j);
                    }
                }
            }
        }
    }

    /// The exact test of ball j at `local` (cage frame): clearance h = C_p/2 − ρ below the reach
    /// (always true for an infinite reach).
    #[inline]
    fn near_wall(&self, j: usize, local: &Vec3) -> bool {
        if self.reach.is_infinite() {
            return true;
        }
        let d = local - self.centres[j];
        let h = self.half_clearance - d.x.hypot(d.dot(&self.tangents[j]));
        h < self.reach
    }

    /// Whether the box of the ball centred at `local` (cage frame; half-size D/2, inflated by
    /// a finite reach) meets the box of its own pocket j in the hierarchy.
    #[inline]
    fn in_own_box(bvh: &Bvh, j: usize, local: &Vec3, half_d: f64, reach: f64) -> bool {
        let half = if reach.is_finite() { half_d + reach.max(0.0) } else { half_d };
        let aabb = Aabb::from_half_extents(pv(local), Vector::splat(half));
        bvh.intersect_aabb(&aabb).any(|k| k as usize == j)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A small deterministic generator (Knuth's MMIX LCG), uniform in [0, 1).
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn range(&mut self, a: f64, b: f64) -> f64 {
            a + (b - a) * self.next()
        }
    }

    /// Pocket centres as the ball–pocket element lays them out (pitch radius, mid width).
    fn centres(z: usize, pitch_diameter: f64) -> Vec<Vec3> {
        (0..z)
            .map(|j| {
                let (s, c) = (2.0 * PI * j as f64 / z as f64).sin_cos();
                Vec3::new(0.0, 0.5 * pitch_diameter * c, 0.5 * pitch_diameter * s)
            })
            .collect()
    }

    const D: f64 = 12.3e-3;
    const HALF_CLEARANCE: f64 = 0.1e-3;
    const SIGMA: f64 = 0.1414e-6;

    /// Ball centres (inertial) placed inside their pockets: clearances from slightly
    /// penetrating to the pocket axis, a quarter of them within a few σ of the wall, a small
    /// radial offset through the cage wall; the cage displaced and rotated.
    fn placement(rng: &mut Lcg, centres: &[Vec3]) -> (Vec<Vec3>, Quat, Vec3) {
        let rotation = Quat::from_scaled_axis(Vec3::new(
            rng.range(-PI, PI),
            rng.range(-1e-3, 1e-3),
            rng.range(-1e-3, 1e-3),
        ));
        let position = Vec3::new(rng.range(-1e-4, 1e-4), rng.range(-2e-4, 2e-4), rng.range(-2e-4, 2e-4));
        let positions = centres
            .iter()
            .map(|c| {
                let r = c.y.hypot(c.z);
                let (tangent, radial) = (Vec3::new(0.0, -c.z / r, c.y / r), Vec3::new(0.0, c.y / r, c.z / r));
                let h = if rng.next() < 0.25 {
                    rng.range(-3.0 * SIGMA, 3.0 * SIGMA)
                } else {
                    rng.range(-SIGMA, HALF_CLEARANCE)
                };
                let rho = HALF_CLEARANCE - h;
                let phi = rng.range(-PI, PI);
                let local = c
                    + Vec3::x() * (rho * phi.cos())
                    + tangent * (rho * phi.sin())
                    + radial * rng.range(-0.3e-3, 0.3e-3);
                position + rotation * local
            })
            .collect();
        (positions, rotation, position)
    }

    fn check(z: usize, pitch_diameter: f64, seed: u64) {
        let c = centres(z, pitch_diameter);
        let mut rng = Lcg(seed);
        let mut brute = PocketCandidates::new(BroadPhase::BruteForce, &c, D, HALF_CLEARANCE);
        let mut bvh = PocketCandidates::new(BroadPhase::Bvh, &c, D, HALF_CLEARANCE);
        assert_eq!(bvh.kind(), BroadPhase::Bvh);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for reach in [f64::INFINITY, SIGMA, 0.5 * HALF_CLEARANCE] {
            brute.set_reach(reach);
            bvh.set_reach(reach);
            let mut total = 0;
            for _ in 0..500 {
                let (p, q, r) = placement(&mut rng, &c);
                let tree = bvh.bvh.as_ref().unwrap();
                for (j, pj) in p.iter().enumerate() {
                    let local = q.inverse_transform_vector(&(pj - r));
                    assert!(
                        PocketCandidates::in_own_box(tree, j, &local, bvh.half_d, reach),
                        "ball {j} off its box"
                    );
                }
                a.clear();
                b.clear();
                brute.candidates_at(&p, &q, &r, &mut a);
                bvh.candidates_at(&p, &q, &r, &mut b);
                assert_eq!(a, b, "z = {z}, reach = {reach}");
                assert!(a.windows(2).all(|w| w[0] < w[1]));
                total += a.len();
            }
            if reach.is_infinite() {
                assert_eq!(total, 500 * z);
            } else {
                // the placements give a mix of candidates and non-candidates
                assert!(total > 0 && total < 500 * z, "reach {reach}: {total} of {}", 500 * z);
            }
        }
    }

    #[test]
    fn bvh_matches_brute_force_12_balls() {
        check(12, 65.004e-3, 1);
    }

    #[test]
    fn bvh_matches_brute_force_15_balls() {
        check(15, 70.004e-3, 2);
    }

    #[test]
    fn ball_far_outside_its_pocket_stays_a_candidate() {
        let c = centres(12, 65.004e-3);
        let mut bvh = PocketCandidates::new(BroadPhase::Bvh, &c, D, HALF_CLEARANCE);
        let mut brute = PocketCandidates::new(BroadPhase::BruteForce, &c, D, HALF_CLEARANCE);
        bvh.set_reach(SIGMA);
        brute.set_reach(SIGMA);
        let mut p = c.clone();
        p[3].x += 20e-3; // through the wall by far more than the box
        let (mut a, mut b) = (Vec::new(), Vec::new());
        brute.candidates_at(&p, &Quat::identity(), &Vec3::zeros(), &mut a);
        bvh.candidates_at(&p, &Quat::identity(), &Vec3::zeros(), &mut b);
        assert_eq!(a, vec![3]);
        assert_eq!(a, b);
    }
}
