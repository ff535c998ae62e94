//! Boundary-model plugins: what layout and terms a model needs (asked once, at load), its wall
//! force per fluid–boundary pair and, for the mDBC family, its wall densities from the ghost
//! samples, a batch at a time.

use sphwave_plugin_api::GhostBatch;

use super::descriptor::Function;
use super::error::{check_finite, PluginError, PluginErrorKind};
use super::instance::{Instance, PluginEnv};
use super::library::open;
use super::search::{PluginSearch, Role};
use crate::scene::{BoundaryLayout, PluginChoice};
use crate::solver::GhostSamples;

/// Which terms of the solver a boundary model takes part in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryTraits {
    /// Boundary particles join the continuity and pressure sums (and have a density: evolved,
    /// or set from ghost nodes with `ghost_state`).
    pub joins_sums: bool,
    /// The model applies a wall force per fluid–boundary pair ([`BoundaryPlugin::wall_acceleration`]).
    pub pair_forces: bool,
    /// Largest |r⊥|, in units of h, at which the pair force is non-zero (0 without pair forces).
    pub force_range: f64,
    /// The host sets each boundary particle's density every force evaluation from
    /// [`BoundaryPlugin::wall_density`] instead of evolving it (the mDBC family). Implies
    /// `joins_sums`.
    pub ghost_state: bool,
    /// With `ghost_state`, the share of the fluid's approach the boundary particles take,
    /// mirrored, in their pairs with the fluid (`BoundaryLayoutC::approach_mirror`); 0 without.
    pub approach_mirror: f64,
}

/// A loaded and created boundary model. Callable from many threads at once on disjoint chunks.
#[derive(Debug)]
pub struct BoundaryPlugin {
    instance: Instance,
    layout: BoundaryLayout,
    traits: BoundaryTraits,
}

impl BoundaryPlugin {
    /// Finds the plugin `choice.name`, checks it, creates it with `choice`'s settings and asks
    /// for its layout.
    pub fn load(search: &PluginSearch, choice: &PluginChoice, env: &PluginEnv) -> Result<Self, PluginError> {
        let library = open(search, Role::Boundary, &choice.name)?;
        let missing = |what: &str| PluginError::new(&choice.name, PluginErrorKind::MissingSymbol, what.to_string());
        if !library.descriptor.has(Function::Layout) {
            return Err(missing("the descriptor has no `layout` function"));
        }
        if library.descriptor.fills_retired_images() {
            return Err(PluginError::new(
                &choice.name,
                PluginErrorKind::Failed,
                "makes images across a symmetry plane, which sphwave now makes itself (a `symmetry` \
                 block needs no plugin): it is not a wall model; pick one such as `repulsive` or \
                 `dynamic` for `solver { boundary }`"
                    .to_string(),
            ));
        }
        let (has_wall_acceleration, has_wall_density) =
            (library.descriptor.has(Function::WallAcceleration), library.descriptor.has(Function::WallDensity));
        let instance = Instance::create(library, choice, env)?;

        let mut c = sphwave_plugin_api::BoundaryLayoutC::EMPTY;
        instance.call("layout", |d, handle, err| {
            // SAFETY: the handle is live.
            let (status, layout) = unsafe { d.layout(handle, err) };
            c = layout;
            status
        })?;
        let bad = |what: String| PluginError::new(&choice.name, PluginErrorKind::Failed, format!("`layout`: {what}"));
        if c.layers == 0 {
            return Err(bad("0 layers of boundary particles".into()));
        }
        if !(c.first_layer_depth.is_finite() && c.first_layer_depth >= 0.0) {
            return Err(bad(format!("first layer depth {} is not a finite depth ≥ 0", c.first_layer_depth)));
        }
        let pair_forces = c.pair_forces != 0;
        if pair_forces && !(c.force_range.is_finite() && c.force_range > 0.0) {
            return Err(bad(format!("pair forces with a force range of {} h", c.force_range)));
        }
        if pair_forces && !has_wall_acceleration {
            return Err(missing("pair forces are declared but the descriptor has no `wall_acceleration` function"));
        }
        let ghost_state = c.ghost_state != 0;
        if ghost_state && c.joins_sums == 0 {
            return Err(bad("ghost state without `joins_sums = 1`: a wall density that no sum reads".into()));
        }
        if ghost_state && !has_wall_density {
            return Err(missing("ghost state is declared but the descriptor has no `wall_density` function"));
        }
        if !(0.0..=1.0).contains(&c.approach_mirror) {
            return Err(bad(format!("approach mirror {} is not a share from 0 to 1", c.approach_mirror)));
        }
        if c.approach_mirror > 0.0 && !ghost_state {
            return Err(bad("an approach mirror without ghost state: no ghost node measures the approach".into()));
        }
        Ok(BoundaryPlugin {
            instance,
            layout: BoundaryLayout {
                layers: c.layers as usize,
                first_layer_depth: c.first_layer_depth,
                joins_sums: c.joins_sums != 0,
            },
            traits: BoundaryTraits {
                joins_sums: c.joins_sums != 0,
                pair_forces,
                force_range: if pair_forces { c.force_range } else { 0.0 },
                ghost_state,
                approach_mirror: c.approach_mirror,
            },
        })
    }

    /// The plugin's name.
    pub fn name(&self) -> &str {
        self.instance.name()
    }

    /// The library file it was loaded from.
    pub fn path(&self) -> &std::path::Path {
        self.instance.path()
    }

    /// The ABI version the plugin was built with (1 is adapted by the host).
    pub fn abi_version(&self) -> u32 {
        self.instance.library.descriptor.version()
    }

    /// How the model wants its boundary particles laid out.
    pub fn layout(&self) -> BoundaryLayout {
        self.layout
    }

    /// Which solver terms the model takes part in.
    pub fn traits(&self) -> BoundaryTraits {
        self.traits
    }

    /// Accelerations [m/s²] along the boundary normals for pairs at `perpendicular` |r⊥| and
    /// `tangential` |x| [m], one call for the whole batch; fails on non-finite output and for a
    /// model without pair forces. Panics if the lengths differ.
    pub fn wall_acceleration(
        &self,
        perpendicular: &[f64],
        tangential: &[f64],
        accel: &mut [f64],
    ) -> Result<(), PluginError> {
        let n = accel.len();
        assert!(perpendicular.len() == n && tangential.len() == n, "pair batch arrays differ in length");
        if !self.traits.pair_forces {
            return Err(PluginError::new(
                self.name(),
                PluginErrorKind::Failed,
                "this boundary model applies no pair force",
            ));
        }
        self.instance.call("wall_acceleration", |d, handle, err| {
            // SAFETY: the handle is live and the lengths match.
            unsafe { d.wall_acceleration(handle, perpendicular, tangential, accel, err) }
        })?;
        check_finite(self.name(), "wall acceleration", accel)
    }

    /// The density [kg/m³] of each sampled boundary particle from its ghost samples, one call
    /// for the whole batch: `density[i]` for sample `i`. Fails on non-finite output and for a
    /// model without ghost state. Panics if an array of `ghosts` or `density` is not of
    /// `ghosts.len()` entries.
    pub fn wall_density(&self, ghosts: &GhostSamples, density: &mut [f64]) -> Result<(), PluginError> {
        let n = ghosts.len();
        for (what, len) in [
            ("corrected_density", ghosts.corrected_density.len()),
            ("density_gradient", ghosts.density_gradient.len()),
            ("kernel_sum", ghosts.kernel_sum.len()),
            ("determinant", ghosts.determinant.len()),
            ("wall_offset", ghosts.wall_offset.len()),
            ("ghost_position", ghosts.ghost_position.len()),
            ("normal", ghosts.normal.len()),
            ("wall_velocity", ghosts.wall_velocity.len()),
            ("the output density", density.len()),
        ] {
            assert_eq!(len, n, "ghost samples: `{what}` has {len} entries for {n} boundary particles");
        }
        if !self.traits.ghost_state {
            return Err(PluginError::new(
                self.name(),
                PluginErrorKind::Failed,
                "this boundary model sets no wall density from ghost nodes",
            ));
        }
        let batch = GhostBatch {
            n,
            shepard_density: ghosts.shepard_density.as_ptr(),
            corrected_density: ghosts.corrected_density.as_ptr(),
            density_gradient: ghosts.density_gradient.as_ptr().cast(),
            kernel_sum: ghosts.kernel_sum.as_ptr(),
            determinant: ghosts.determinant.as_ptr(),
            wall_offset: ghosts.wall_offset.as_ptr().cast(),
            ghost_position: ghosts.ghost_position.as_ptr().cast(),
            normal: ghosts.normal.as_ptr().cast(),
            wall_velocity: ghosts.wall_velocity.as_ptr().cast(),
            ..GhostBatch::EMPTY
        };
        self.instance.call("wall_density", |d, handle, err| {
            // SAFETY: every array of the batch holds `n` scalars or `n` triples for the call,
            // and `density` holds `n` values that are ours alone.
            unsafe { d.wall_density(handle, &batch, density, err) }
        })?;
        check_finite(self.name(), "wall density", density)?;
        // A density of zero or below has no pressure in any equation of state and would divide
        // by zero in P/ρ²: refuse it here, where the plugin and the particle are known.
        match density.iter().position(|&rho| rho <= 0.0) {
            None => Ok(()),
            Some(i) => Err(PluginError::new(
                self.name(),
                PluginErrorKind::Failed,
                format!("wall density[{i}] = {} kg/m³: a density must be positive", density[i]),
            )),
        }
    }
}
