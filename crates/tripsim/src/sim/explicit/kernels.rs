//! The step's kernels: the node and element passes, the mud table lookup, the projection
//! of one node and the lane sums, each a loop over flat arrays that the compiler vectorises.

use crate::string::damping::MECHANISMS;

/// Sum of `x` in eight lanes (a reduction the compiler vectorises; the order differs from a
/// running sum only by rounding).
#[inline(always)]
pub(super) fn lane_sum(x: &[f64]) -> f64 {
    let mut acc = [0.0f64; 8];
    let chunks = x.chunks_exact(8);
    let rest = chunks.remainder();
    for c in chunks {
        for j in 0..8 {
            acc[j] += c[j];
        }
    }
    let mut s = 0.0;
    for r in rest {
        s += r;
    }
    ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7])) + s
}

/// -1, 0 or 1.
#[inline(always)]
pub(super) fn sign0(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Karnopp's projection of every node but the bit (module documentation), branch-free:
/// from the padded element forces (`force[i]` above node i, `force[i + 1]` below; the
/// same for `shear` and `viscous`) and the single-node forces `extra`, the new velocities,
/// displacements and contact forces, and per node the contact power, the other forces'
/// power and the contact's pressure at the bit. Returns whether a node started or stopped.
/// A function of its own so that every slice is a separate argument (the compiler then
/// knows they do not overlap, and vectorises the loop).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn node_pass<const KV: bool>(
    dt: f64,
    force: &[f64],
    shear: &[f64],
    viscous: &[f64],
    extra: &[f64],
    inv_mass: &[f64],
    mass_per_dt: &[f64],
    lim_s: &[f64],
    slip_dv: &[f64],
    dry_s: &[f64],
    pc_s: &[f64],
    pc_k: &[f64],
    u: &mut [f64],
    v: &mut [f64],
    r: &mut [f64],
    contact_power: &mut [f64],
    other_power: &mut [f64],
    contact_pressure: &mut [f64],
) -> NodeSums {
    let len = extra.len();
    let (f_above, f_below) = (&force[..len], &force[1..=len]);
    let (s_above, s_below) = (&shear[..len], &shear[1..=len]);
    let (k_above, k_below) = (&viscous[..len], &viscous[1..=len]);
    let (inv_mass, mass_per_dt, lim_s) = (&inv_mass[..len], &mass_per_dt[..len], &lim_s[..len]);
    let (slip_dv, pc_s, pc_k) = (&slip_dv[..len], &pc_s[..len], &pc_k[..len]);
    let dry_s = &dry_s[..len];
    let (u, v, r) = (&mut u[..len], &mut v[..len], &mut r[..len]);
    let (cp, op, pp) = (
        &mut contact_power[..len],
        &mut other_power[..len],
        &mut contact_pressure[..len],
    );
    let mut changed = 0u8;
    for i in 0..len {
        let mut other = s_above[i] + s_below[i] + extra[i];
        if KV {
            other += k_above[i] - k_below[i];
        }
        // The Kelvin-Voigt part is in the element forces too.
        let f = f_above[i] - f_below[i] + (s_above[i] + s_below[i] + extra[i]);
        let vo = v[i];
        let vs = vo + dt * f * inv_mass[i];
        // Karnopp in select form: a node that slid keeps sliding if the kinetic force
        // cannot stop it within the step (same direction, |vs| above the kinetic
        // velocity change); otherwise it is at rest if the holding force is within the
        // static limit, else it slides in the direction of vs. Either way the contact
        // force is what takes vs to the new velocity.
        let keeps_sliding = (vo * vs > 0.0) & (vs.abs() > slip_dv[i]);
        let sticks = (vs * mass_per_dt[i]).abs() <= lim_s[i];
        let vslide = vs - slip_dv[i].copysign(vs);
        let vn = if keeps_sliding | !sticks { vslide } else { 0.0 };
        let ri = mass_per_dt[i] * (vn - vs);
        changed |= u8::from((vo == 0.0) != (vn == 0.0));
        let vc = 0.5 * (vo + vn);
        // Per node, summed in lanes after the loop (a running sum would keep the
        // compiler from vectorising it).
        cp[i] = ri * vc;
        op[i] = other * vc;
        pp[i] = if vn == 0.0 {
            mud_share_at_rest(ri, dry_s[i]) * pc_s[i]
        } else {
            ri * pc_k[i]
        };
        r[i] = ri;
        v[i] = vn;
        u[i] += dt * vn;
    }
    NodeSums {
        changed: changed != 0,
        contact_power: lane_sum(cp),
        other_power: lane_sum(op),
        contact_pressure: lane_sum(pp),
    }
}

/// The mud's part of a node's holding force `r` at rest: what its dry contacts (static
/// limit `dry`) cannot hold (module documentation, "The mud at rest").
#[inline(always)]
pub(super) fn mud_share_at_rest(r: f64, dry: f64) -> f64 {
    r - r.max(-dry).min(dry)
}

/// The element pass: elastic and memory-variable forces of every element from the old
/// displacements `u` (one more than the elements), and the arms' input work per element.
/// `c` holds the memory variables' update (a, b0, b1), force and work weights. Branch-free,
/// nothing carried between elements, every slice its own argument: the compiler vectorises
/// it.
#[inline(always)]
pub(super) fn element_pass<const MEM: bool>(
    c: [[f64; MECHANISMS]; 5],
    u: &[f64],
    k: &[f64],
    delta_prev: &mut [f64],
    zeta: &mut [[f64; MECHANISMS]],
    arm_work: &mut [f64],
    force: &mut [f64],
) {
    let ne = k.len();
    let [a, b0, b1, wf, ww] = c;
    let (ua, ub) = (&u[..ne], &u[1..=ne]);
    let (dp, zeta) = (&mut delta_prev[..ne], &mut zeta[..ne]);
    let (work, force) = (&mut arm_work[..ne], &mut force[..ne]);
    for e in 0..ne {
        let d1 = ua[e] - ub[e];
        if MEM {
            let d0 = dp[e];
            let z = zeta[e];
            let z1: [f64; MECHANISMS] =
                std::array::from_fn(|l| a[l] * z[l] + (b0[l] * d0 + b1[l] * d1));
            let mut s = 0.0;
            let mut w = 0.0;
            for l in 0..MECHANISMS {
                s += wf[l] * z1[l];
                w += ww[l] * (z1[l] - z[l]);
            }
            zeta[e] = z1;
            dp[e] = d1;
            work[e] = k[e] * (d1 - d0) * w;
            force[e] = k[e] * (d1 - s);
        } else {
            force[e] = k[e] * d1;
        }
    }
}

/// First half of the mud pass over one annular section's elements (`v` holds their nodes):
/// each element's mean velocity, its interval in the table (`N` intervals of the variable
/// speed^p, [`crate::model::SpeedTable`]), the position in it and the direction. Nothing
/// but arithmetic: the compiler vectorises it (square roots two at a time). Returns whether
/// a speed was beyond `top`.
#[inline(always)]
pub(super) fn mud_locate<const ROOT: bool, const N: usize>(
    table: &crate::model::SpeedTable,
    top: f64,
    inv_step: f64,
    v: &[f64],
    piece: &mut [u32],
    piece_t: &mut [f64],
    direction: &mut [f64],
) -> bool {
    let len = piece.len();
    let (va, vb) = (&v[..len], &v[1..=len]);
    let (piece_t, direction) = (&mut piece_t[..len], &mut direction[..len]);
    let mut over = 0u8;
    const ROUNDING: f64 = 6_755_399_441_055_744.0; // 1.5 x 2^52
                                                   // Just below the top (t ends at 1 in the last interval, never k = N).
    let cap = N as f64 * (1.0 - 1e-12);
    for e in 0..len {
        let sm = 0.5 * (va[e] + vb[e]);
        let speed = sm.abs();
        over |= u8::from(speed > top);
        let x = if ROOT {
            speed.sqrt()
        } else {
            table.argument(speed)
        };
        // Clamped (a NaN fails the comparison and becomes the cap: one `minpd`).
        let s = x * inv_step;
        let s = if s < cap { s } else { cap };
        // The interval: s - 1/2 rounded to the nearest integer by adding 1.5 x 2^52 (where
        // the spacing of doubles is 1 on both sides; round to nearest is IEEE 754's
        // default), read from the low bits of the sum; its value is the sum minus that. Every operation vectorises (a saturating `as` conversion
        // does not); s in [0, N) gives k in 0..N and t in [0, 1].
        let m = (s - 0.5) + ROUNDING;
        let k = m.to_bits() as u32;
        piece[e] = k;
        piece_t[e] = s - (m - ROUNDING);
        direction[e] = sign0(sm);
    }
    over != 0
}

/// Second half of the mud pass: the drops from the located pieces (one gather and a cubic
/// per element) and half the wall shear.
#[inline(always)]
pub(super) fn mud_drops<const N: usize>(
    pieces: &[[f64; 4]; N],
    piece: &[u32],
    piece_t: &[f64],
    direction: &[f64],
    half_shear_area: &[f64],
    drop: &mut [f64],
    shear: &mut [f64],
) {
    let len = piece.len();
    let (piece_t, direction, area) = (&piece_t[..len], &direction[..len], &half_shear_area[..len]);
    let (drop, shear) = (&mut drop[..len], &mut shear[..len]);
    for e in 0..len {
        let c = pieces[(piece[e] as usize).min(N - 1)];
        let t = piece_t[e];
        let q = (c[0] + t * (c[1] + t * (c[2] + t * c[3]))) * direction[e];
        drop[e] = q;
        shear[e] = q * area[e];
    }
}

/// What [`node_pass`] sums over the nodes.
pub(super) struct NodeSums {
    pub(super) changed: bool,
    pub(super) contact_power: f64,
    pub(super) other_power: f64,
    pub(super) contact_pressure: f64,
}

/// Karnopp's projection of one node (module documentation) from its old velocity and the
/// velocity `vs` it would have without contact force: its new velocity and contact force.
#[inline(always)]
pub(super) fn project(
    v_old: f64,
    vs: f64,
    mass_per_dt: f64,
    lim_s: f64,
    lim_k: f64,
    slip_dv: f64,
) -> (f64, f64) {
    let d = sign0(v_old);
    let vk = vs - slip_dv * d;
    if vk * d > 0.0 {
        (vk, -lim_k * d)
    } else {
        let hold = -vs * mass_per_dt;
        if hold.abs() <= lim_s {
            (0.0, hold)
        } else {
            let d2 = sign0(vs);
            (vs - slip_dv * d2, -lim_k * d2)
        }
    }
}

/// The survey's per-node coefficients for [`survey_node_pass`]: the static tension (the
/// top's with its share of the step's element force below added, see
/// [`crate::sim::explicit`]'s survey wall), aa, ab, bb, the kinetic wall force at rest, and
/// friction.static / friction.kinetic.
pub(super) struct SurveyCoefs<'a> {
    pub(super) t0: &'a [f64],
    pub(super) aa: &'a [f64],
    pub(super) ab: &'a [f64],
    pub(super) bb: &'a [f64],
    pub(super) rest_k: &'a [f64],
    pub(super) lim_k: &'a [f64],
    pub(super) ratio: f64,
}

/// The live kinetic wall force's change from its rest value at tension `t`:
/// sqrt(aa T^2 + 2 ab T + bb) - rest (the normal force of [`crate::model::SurveyContact`]).
#[inline(always)]
pub(super) fn wall_change(aa: f64, ab: f64, bb: f64, rest: f64, t: f64) -> f64 {
    let q = (aa * t + 2.0 * ab) * t + bb;
    q.max(0.0).sqrt() - rest
}

/// [`node_pass`] along a survey: the same projection, with each node's contact limits
/// formed first from its live tension T = T0 + (f_above + f_below)/2 (the padded
/// element forces of the step, Kelvin-Voigt included): the kinetic limit lim_k + dk, the
/// static lim_s + ratio dk and the dry static dry_s + ratio dk, dk the wall's change
/// ([`wall_change`]). A sliding node's contact force is its whole kinetic force against
/// the motion, so the pressure at the bit of its mud share (the yield force) is
/// -sgn(v*) pc_k lim_k (the node's own share per newton of its kinetic force `pc_k` times
/// that force): the step needs no division. Branch-free, every slice its own argument: the compiler vectorises it.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn survey_node_pass<const KV: bool>(
    dt: f64,
    sv: SurveyCoefs<'_>,
    force: &[f64],
    shear: &[f64],
    viscous: &[f64],
    extra: &[f64],
    inv_mass: &[f64],
    mass_per_dt: &[f64],
    lim_s: &[f64],
    dry_s: &[f64],
    pc_s: &[f64],
    pc_k: &[f64],
    u: &mut [f64],
    v: &mut [f64],
    r: &mut [f64],
    contact_power: &mut [f64],
    other_power: &mut [f64],
    contact_pressure: &mut [f64],
) -> NodeSums {
    let len = extra.len();
    let (f_above, f_below) = (&force[..len], &force[1..=len]);
    let (s_above, s_below) = (&shear[..len], &shear[1..=len]);
    let (k_above, k_below) = (&viscous[..len], &viscous[1..=len]);
    let (inv_mass, mass_per_dt, lim_s) = (&inv_mass[..len], &mass_per_dt[..len], &lim_s[..len]);
    let (pc_s, pc_k, dry_s) = (&pc_s[..len], &pc_k[..len], &dry_s[..len]);
    let (t0, aa, ab, bb) = (&sv.t0[..len], &sv.aa[..len], &sv.ab[..len], &sv.bb[..len]);
    let (rest_k, lim_k, ratio) = (&sv.rest_k[..len], &sv.lim_k[..len], sv.ratio);
    let (u, v, r) = (&mut u[..len], &mut v[..len], &mut r[..len]);
    let (cp, op, pp) = (
        &mut contact_power[..len],
        &mut other_power[..len],
        &mut contact_pressure[..len],
    );
    let mut changed = 0u8;
    for i in 0..len {
        // The live limits.
        let t = t0[i] + 0.5 * (f_above[i] + f_below[i]);
        let dk = wall_change(aa[i], ab[i], bb[i], rest_k[i], t);
        let slip_dv = dt * (lim_k[i] + dk) * inv_mass[i];
        let lim_s = lim_s[i] + ratio * dk;
        let dry = dry_s[i] + ratio * dk;
        // [`node_pass`]'s projection.
        let mut other = s_above[i] + s_below[i] + extra[i];
        if KV {
            other += k_above[i] - k_below[i];
        }
        let f = f_above[i] - f_below[i] + (s_above[i] + s_below[i] + extra[i]);
        let vo = v[i];
        let vs = vo + dt * f * inv_mass[i];
        let keeps_sliding = (vo * vs > 0.0) & (vs.abs() > slip_dv);
        let sticks = (vs * mass_per_dt[i]).abs() <= lim_s;
        let vslide = vs - slip_dv.copysign(vs);
        let vn = if keeps_sliding | !sticks { vslide } else { 0.0 };
        let ri = mass_per_dt[i] * (vn - vs);
        changed |= u8::from((vo == 0.0) != (vn == 0.0));
        let vc = 0.5 * (vo + vn);
        cp[i] = ri * vc;
        op[i] = other * vc;
        pp[i] = if vn == 0.0 {
            mud_share_at_rest(ri, dry) * pc_s[i]
        } else {
            -(pc_k[i] * lim_k[i]).copysign(vs)
        };
        r[i] = ri;
        v[i] = vn;
        u[i] += dt * vn;
    }
    NodeSums {
        changed: changed != 0,
        contact_power: lane_sum(cp),
        other_power: lane_sum(op),
        contact_pressure: lane_sum(pp),
    }
}
