//! One step of the explicit scheme ([`TransientMud::step`]): the string's nodes move, the
//! faces' flows follow the pressures, the cells' pressures the flows, and the forces on the
//! nodes are gathered.

use super::*;

/// The new flow w (beyond the wall's drag) of a face from the old `w`, the net driving
/// gradient `drive` (Pa/m, down positive) and the friction `f` at the old flow, with
/// `a` = dt/rho0: the friction linearised about the old flow and taken at the new one
/// (backward Euler on the friction: w_new = w + a (drive - G)/(1 + a dG/dw)), so that a
/// steep friction damps rather than overshoots and a steady state is exact (G = drive).
/// A plug (walls at rest, a yield stress) holds while |drive| is within its onset, starts
/// from rest by the excess, and stops where the flow would reverse.
#[inline]
fn friction_update(w: f64, drive: f64, f: &wall_shear::Friction, a: f64) -> f64 {
    if f.onset_pa_m > 0.0 {
        if w == 0.0 {
            let excess = drive.abs() - f.onset_pa_m;
            return if excess > 0.0 {
                a * excess * drive.signum()
            } else {
                0.0
            };
        }
        let next = w + a * (drive - f.gradient_pa_m) / (1.0 + a * f.slope_pa_s_m2);
        return if next * w < 0.0 { 0.0 } else { next };
    }
    w + a * (drive - f.gradient_pa_m) / (1.0 + a * f.slope_pa_s_m2)
}

impl TransientMud {
    /// Advance the mud by `dt` with the string's node velocities `velocity_up` (m/s, up
    /// positive, at the end of the step; the nodes' positions advance by v dt) and write
    /// the mud's force on each node (N, up positive, the hydrostatic part left out) into
    /// `force_up`. Refuses a step above [`Self::max_step_s`]; stops with an error when the
    /// mud's speed passes the friction tables or its pressure the vapour limit.
    pub fn step(
        &mut self,
        dt: f64,
        velocity_up: &[f64],
        force_up: &mut [f64],
    ) -> Result<(), TransientError> {
        let nodes = self.depth.len();
        if velocity_up.len() != nodes || force_up.len() != nodes {
            return Err(TransientError::NodeCount {
                given: velocity_up.len().min(force_up.len()),
                nodes,
            });
        }
        if !(dt > 0.0 && dt <= self.max_step_s) {
            return Err(TransientError::StepTooLong {
                dt_s: dt,
                max_s: self.max_step_s,
            });
        }
        for (z, v) in self.depth.iter_mut().zip(velocity_up) {
            *z -= v * dt;
        }
        self.annulus_faces(dt, velocity_up)?;
        let bit = self.cells.bracket(self.bit_depth_m());
        self.bore_faces(dt, velocity_up, bit)?;
        self.masses(dt, velocity_up, bit)?;
        self.forces(force_up);
        self.velocity.copy_from_slice(velocity_up);
        self.time_s += dt;
        Ok(())
    }

    /// Where each annulus face meets the string now.
    pub(super) fn locate_faces(&mut self) {
        let mut start = 0;
        for j in 0..self.cells.count {
            let z = j as f64 * self.cells.dz;
            self.face_at[j] = grid::locate(&self.depth, z, &mut start);
        }
    }

    fn annulus_faces(&mut self, dt: f64, v: &[f64]) -> Result<(), TransientError> {
        self.locate_faces();
        let rho = self.settings.density_kg_m3;
        let g = self.settings.gravity_m_s2 * self.settings.cos_inclination;
        let two_k = 2.0 * self.k_mud;
        let a = dt / rho;
        for j in 0..self.cells.count {
            let z = j as f64 * self.cells.dz;
            let at = self.face_at[j];
            let hk = usize::from(!self.hole.cased(z));
            let dh = self.hole.diameter_m(z);
            let (area, hydraulic, pipe) = match at {
                Some((e, w)) => (
                    circle_area(dh) - circle_area(self.od[e]),
                    dh - self.od[e],
                    -(v[e] * (1.0 - w) + v[e + 1] * w),
                ),
                None => (circle_area(dh), dh, 0.0),
            };
            let p_up = if j == 0 { 0.0 } else { self.p[j - 1] };
            let p_dn = self.p[j];
            let span = self.cells.face_span(j);
            let drive = (p_up - p_dn) / span + rho * (1.0 + (p_up + p_dn) / two_k) * g;
            let face = &mut self.faces[j];
            let u = face.q / area;
            let at_rest = |u: f64| u.abs() < GEL_REST_SPEED_M_S && pipe.abs() < GEL_REST_SPEED_M_S;
            if face.gel_pa > 0.0 {
                if drive.abs() <= 4.0 * face.gel_pa / hydraulic {
                    face.q = 0.0;
                    // The gel sheared at the moving pipe's wall.
                    face.load = match at {
                        Some((e, _)) if pipe != 0.0 => {
                            -face.gel_pa * pipe.signum() * PI * self.od[e] * span
                        }
                        _ => 0.0,
                    };
                    if at_rest(0.0) {
                        face.rest_s += dt;
                        if let Some(age) = &self.settings.gel_ageing {
                            face.gel_pa = face.gel_pa.max(age.strength_pa(face.rest_s));
                        }
                    }
                    continue;
                }
                face.gel_pa = 0.0;
            }
            let (friction, drag) = match at {
                Some((e, _)) => (
                    self.law.annulus_friction(
                        &self.gaps[hk * self.od_kinds + self.od_kind[e]],
                        pipe,
                        u,
                    ),
                    0.5 * pipe,
                ),
                None => (self.hole_pipe[hk].friction(u), 0.0),
            };
            let f = friction.ok_or(TransientError::TooFast {
                depth_m: z,
                max_m_s: self.law.max_speed_m_s(),
            })?;
            let u_new = drag + friction_update(u - drag, drive, &f, a);
            face.q = u_new * area;
            face.load = match at {
                Some((e, _)) => f.pipe_stress_pa * PI * self.od[e] * span,
                None => 0.0,
            };
            self.friction_work_j += dt * area * span * f.gradient_pa_m * 0.5 * (u + u_new);
            if at_rest(u_new) {
                face.rest_s += dt;
                if let Some(age) = &self.settings.gel_ageing {
                    face.gel_pa = face.gel_pa.max(age.strength_pa(face.rest_s));
                }
            } else {
                face.rest_s = 0.0;
            }
        }
        Ok(())
    }

    fn bore_faces(
        &mut self,
        dt: f64,
        v: &[f64],
        bit: (usize, usize, f64),
    ) -> Result<(), TransientError> {
        let Some(b) = self.bore.as_mut() else {
            return Ok(());
        };
        let rho = self.settings.density_kg_m3;
        let g = self.settings.gravity_m_s2 * self.settings.cos_inclination;
        let two_k = 2.0 * self.k_mud;
        let a = dt / rho;
        let n = b.cells.count;
        let p_bit = self.p[bit.0] * (1.0 - bit.2) + self.p[bit.1] * bit.2;
        for k in 0..=n {
            if k == 0 && !b.open_top {
                continue;
            }
            let (e, w) = b.at[k];
            let pipe = |v: &[f64]| -(v[e] * (1.0 - w) + v[e + 1] * w);
            let acceleration = (pipe(v) - pipe(&self.velocity)) / dt;
            let p_up = if k == 0 { 0.0 } else { b.p[k - 1] };
            let p_dn = if k == n { p_bit } else { b.p[k] };
            let span = b.cells.face_span(k);
            let rho_f = rho * (1.0 + (p_up + p_dn) / two_k);
            let drive = (p_up - p_dn) / span + rho_f * (g - acceleration);
            let area = b.area[k];
            let face = &mut b.faces[k];
            let u = face.q / area;
            if face.gel_pa > 0.0 {
                if drive.abs() <= 4.0 * face.gel_pa / b.diameter[k] {
                    face.q = 0.0;
                    face.load = 0.0;
                    continue;
                }
                face.gel_pa = 0.0;
            }
            let f = b.pipes[b.table[k]]
                .friction(u)
                .ok_or(TransientError::TooFast {
                    depth_m: self.depth[e],
                    max_m_s: self.law.max_speed_m_s(),
                })?;
            let u_new = friction_update(u, drive, &f, a);
            face.q = u_new * area;
            let gradient = f.gradient_pa_m + f.slope_pa_s_m2 * (u_new - u);
            face.load = gradient * area * span;
            self.friction_work_j += dt * area * span * gradient * 0.5 * (u + u_new);
            if u_new.abs() < GEL_REST_SPEED_M_S && pipe(v).abs() < GEL_REST_SPEED_M_S {
                face.rest_s += dt;
                if let Some(age) = &self.settings.gel_ageing {
                    face.gel_pa = face.gel_pa.max(age.strength_pa(face.rest_s));
                }
            } else {
                face.rest_s = 0.0;
            }
        }
        Ok(())
    }

    fn masses(
        &mut self,
        dt: f64,
        v: &[f64],
        bit: (usize, usize, f64),
    ) -> Result<(), TransientError> {
        let n = self.cells.count;
        let dz = self.cells.dz;
        self.surface_inflow_m3 += dt * self.faces[0].q;
        for i in 0..n {
            self.m[i] += dt * (self.faces[i].q - self.faces[i + 1].q);
        }
        // Each shoulder's sweep is shared by the two cells whose centres bracket it, in
        // proportion to its position (as a pressure is read there): the source moves
        // smoothly from cell to cell instead of jumping as the shoulder crosses a face.
        for sh in &self.outer {
            let z = self.depth[sh.node];
            // A shoulder at or above the surface (the string's top) sweeps no mud.
            if z > 0.0 && z < self.hole.hole_depth_m {
                let (i, k, w) = self.cells.bracket(z);
                let swept = dt * sh.closed_change_m2 * v[sh.node];
                self.vol[i] -= swept * (1.0 - w);
                self.vol[k] -= swept * w;
            }
        }
        if let Some(b) = self.bore.as_mut() {
            let nb = b.cells.count;
            b.top_inflow_m3 += dt * b.faces[0].q;
            for k in 0..nb {
                b.m[k] += dt * (b.faces[k].q - b.faces[k + 1].q);
                b.p[k] = b.p_rest[k] + b.k_eff[k] * (b.m[k] * b.inv_rest[k] / b.vol[k] - 1.0);
            }
            let out = dt * b.faces[nb].q;
            self.m[bit.0] += out * (1.0 - bit.2);
            self.m[bit.1] += out * bit.2;
        }
        let limit = self.settings.min_pressure_pa;
        for i in 0..n {
            if self.vol[i].is_nan() || self.vol[i] <= 0.0 {
                return Err(TransientError::CellClosed {
                    depth_m: (i as f64 + 0.5) * dz,
                    volume_m3: self.vol[i],
                });
            }
            let p = self.p_static[i]
                + self.k_eff[i] * (self.m[i] * self.inv_rest[i] / self.vol[i] - 1.0);
            if p.is_nan() || p < limit {
                return Err(TransientError::Cavitation {
                    depth_m: (i as f64 + 0.5) * dz,
                    pressure_pa: p,
                    limit_pa: limit,
                });
            }
            self.p[i] = p;
        }
        if let Some(b) = &self.bore {
            if let Some(k) = b.p.iter().position(|&p| p.is_nan() || p < limit) {
                let (e, w) = b.at[k];
                return Err(TransientError::Cavitation {
                    depth_m: self.depth[e] * (1.0 - w) + self.depth[e + 1] * w,
                    pressure_pa: b.p[k],
                    limit_pa: limit,
                });
            }
        }
        Ok(())
    }

    pub(super) fn forces(&self, force_up: &mut [f64]) {
        force_up.fill(0.0);
        for sh in &self.outer {
            let z = self.depth[sh.node];
            if z > 0.0 && z <= self.hole.hole_depth_m {
                force_up[sh.node] -= self.dynamic_pressure_at(z) * sh.force_change_m2;
            }
        }
        for (face, at) in self.faces.iter().zip(&self.face_at) {
            if let Some((e, w)) = *at {
                force_up[e] -= face.load * (1.0 - w);
                force_up[e + 1] -= face.load * w;
            }
        }
        let Some(b) = &self.bore else {
            return;
        };
        let depth_at = |k: usize| {
            let (e, w) = b.at[k];
            self.depth[e] * (1.0 - w) + self.depth[e + 1] * w
        };
        let dynamic = |k: usize| {
            b.p[k] - self.static_pressure_at(0.5 * (depth_at(k) + depth_at(k + 1))) - b.offset[k]
        };
        for sh in &self.inner {
            let s = self.rest_depth[sh.node] - self.rest_depth[0];
            force_up[sh.node] += interpolate(&b.cells, s, None, dynamic) * sh.force_change_m2;
        }
        for (k, face) in b.faces.iter().enumerate() {
            let (e, w) = b.at[k];
            force_up[e] -= face.load * (1.0 - w);
            force_up[e + 1] -= face.load * w;
        }
    }
}
