//! Image-making boundary plugins, the models of symmetry planes: the images of a batch of fluid
//! points and velocities across a plane, a batch at a time.

use sphwave_plugin_api::{ImageBatch, ImagesFn};

use super::error::{check_finite, PluginError, PluginErrorKind};
use super::instance::{Instance, PluginEnv};
use super::library::open;
use super::search::{PluginSearch, Role};
use crate::scene::PluginChoice;

/// A loaded boundary plugin that makes images. Callable from many threads at once.
#[derive(Debug)]
pub struct ImagePlugin {
    instance: Instance,
    images: ImagesFn,
}

impl ImagePlugin {
    /// Finds the boundary plugin `choice.name`, checks that it makes images, creates it.
    pub fn load(search: &PluginSearch, choice: &PluginChoice, env: &PluginEnv) -> Result<Self, PluginError> {
        let library = open(search, Role::Boundary, &choice.name)?;
        let images = library.descriptor.images.ok_or_else(|| {
            PluginError::new(
                &choice.name,
                PluginErrorKind::MissingSymbol,
                "makes no images (its descriptor has no `images` function): it is a wall model, for \
                 `solver { boundary = ... }`; a symmetry plane needs one such as `mirror`"
                    .to_string(),
            )
        })?;
        let instance = Instance::create(library, choice, env)?;
        Ok(ImagePlugin { instance, images })
    }

    pub fn name(&self) -> &str {
        self.instance.name()
    }

    /// The images of `points` and `velocities` (3 values per point) across the plane through
    /// `plane_point` with inward unit normal `plane_normal`. Fails on non-finite output.
    pub fn images(
        &self,
        (plane_point, plane_normal): ([f64; 3], [f64; 3]),
        points: &[f64],
        velocities: &[f64],
        points_out: &mut [f64],
        velocities_out: &mut [f64],
    ) -> Result<(), PluginError> {
        let n3 = points.len();
        assert!(
            n3 % 3 == 0 && velocities.len() == n3 && points_out.len() == n3 && velocities_out.len() == n3,
            "image batch arrays differ in length"
        );
        let batch = ImageBatch {
            n: n3 / 3,
            plane_point,
            plane_normal,
            positions: points.as_ptr(),
            velocities: velocities.as_ptr(),
        };
        let f = self.images;
        // SAFETY: the batch's arrays and both outputs hold `3n` values for the whole call.
        self.instance.call("images", |handle, err| unsafe {
            f(handle, &batch, points_out.as_mut_ptr(), velocities_out.as_mut_ptr(), err)
        })?;
        check_finite(self.name(), "image position", points_out)?;
        check_finite(self.name(), "image velocity", velocities_out)
    }
}
