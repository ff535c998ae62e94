//! Boundary-model plugins: what layout and terms a model needs (asked once, at load) and its
//! wall force per fluid–boundary pair, a batch at a time.

use sphwave_plugin_api::{BoundaryLayoutC, PairBatch, WallAccelerationFn};

use super::error::{check_finite, PluginError, PluginErrorKind};
use super::instance::{Instance, PluginEnv};
use super::library::open;
use super::search::{PluginSearch, Role};
use crate::scene::{BoundaryLayout, PluginChoice};

/// Which terms of the solver a boundary model takes part in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryTraits {
    /// Boundary particles join the continuity and pressure sums and have their density evolved.
    pub joins_sums: bool,
    /// The model applies a wall force per fluid–boundary pair ([`BoundaryPlugin::wall_acceleration`]).
    pub pair_forces: bool,
    /// Largest |r⊥|, in units of h, at which the pair force is non-zero (0 without pair forces).
    pub force_range: f64,
}

/// A loaded and created boundary model. Callable from many threads at once on disjoint chunks.
#[derive(Debug)]
pub struct BoundaryPlugin {
    instance: Instance,
    layout: BoundaryLayout,
    traits: BoundaryTraits,
    wall_acceleration: Option<WallAccelerationFn>,
}

impl BoundaryPlugin {
    /// Finds the plugin `choice.name`, checks it, creates it with `choice`'s settings and asks
    /// for its layout.
    pub fn load(search: &PluginSearch, choice: &PluginChoice, env: &PluginEnv) -> Result<Self, PluginError> {
        let library = open(search, Role::Boundary, &choice.name)?;
        let missing = |what: &str| PluginError::new(&choice.name, PluginErrorKind::MissingSymbol, what.to_string());
        let layout_fn = library.descriptor.layout.ok_or_else(|| missing("the descriptor has no `layout` function"))?;
        let wall_acceleration = library.descriptor.wall_acceleration;
        if library.descriptor.retired_images.is_some() {
            return Err(PluginError::new(
                &choice.name,
                PluginErrorKind::Failed,
                "makes images across a symmetry plane, which sphwave now makes itself (a `symmetry` \
                 block needs no plugin): it is not a wall model; pick one such as `repulsive` or \
                 `dynamic` for `solver { boundary }`"
                    .to_string(),
            ));
        }
        let instance = Instance::create(library, choice, env)?;

        let mut c = BoundaryLayoutC {
            layers: 0,
            first_layer_depth: f64::NAN,
            joins_sums: 0,
            pair_forces: 0,
            force_range: f64::NAN,
        };
        // SAFETY: `c` is a valid, writable layout struct for the call.
        instance.call("layout", |handle, err| unsafe { layout_fn(handle, &mut c, err) })?;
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
        if pair_forces && wall_acceleration.is_none() {
            return Err(missing("pair forces are declared but the descriptor has no `wall_acceleration` function"));
        }
        Ok(BoundaryPlugin {
            instance,
            layout: BoundaryLayout {
                layers: c.layers as usize,
                first_layer_depth: c.first_layer_depth,
                evolves_density: c.joins_sums != 0,
            },
            traits: BoundaryTraits {
                joins_sums: c.joins_sums != 0,
                pair_forces,
                force_range: if pair_forces { c.force_range } else { 0.0 },
            },
            wall_acceleration: wall_acceleration.filter(|_| pair_forces),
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
        let f = self.wall_acceleration.ok_or_else(|| {
            PluginError::new(self.name(), PluginErrorKind::Failed, "this boundary model applies no pair force")
        })?;
        let batch = PairBatch { n, perpendicular: perpendicular.as_ptr(), tangential: tangential.as_ptr() };
        // SAFETY: the batch's arrays and `accel` hold `n` values for the whole call.
        self.instance.call("wall_acceleration", |handle, err| unsafe { f(handle, &batch, accel.as_mut_ptr(), err) })?;
        check_finite(self.name(), "wall acceleration", accel)
    }
}
