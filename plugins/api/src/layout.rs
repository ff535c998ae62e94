//! The byte layout of every ABI struct, pinned at compile time for 64-bit targets: a change to a
//! struct that moves a field fails the build here, before it can reach a plugin built against
//! the old layout. The C headers in `include/` are checked against the sources by
//! `tests/header.rs`; these numbers are what both sides agree on.
//!
//! Version 1's structs (`v1.rs`) are frozen for good; version 2's may only grow at the end, and
//! a new field adds a line here.

/// Asserts `size_of::<$ty>() == $size` and each `offset_of!($ty, field) == offset`.
macro_rules! pin {
    ($ty:ty, size $size:expr, { $($field:ident: $offset:expr),+ $(,)? }) => {
        const _: () = assert!(std::mem::size_of::<$ty>() == $size, concat!("size of ", stringify!($ty)));
        $(const _: () = assert!(
            std::mem::offset_of!($ty, $field) == $offset,
            concat!("offset of ", stringify!($ty), "::", stringify!($field))
        );)+
    };
}

#[cfg(target_pointer_width = "64")]
mod version_2 {
    use crate::{
        BoundaryLayoutC, Environment, ErrorBuf, GhostBatch, PairBatch, PluginDescriptor, Setting, StrRef,
        ERROR_CAPACITY,
    };

    pin!(StrRef, size 16, { ptr: 0, len: 8 });
    pin!(ErrorBuf, size 8 + ERROR_CAPACITY, { len: 0, bytes: 8 });
    pin!(Setting, size 48, { size: 0, kind: 4, key: 8, number: 24, word: 32 });
    pin!(Environment, size 72, {
        size: 0, dimension: 4, density: 8, sound_speed: 16, spacing: 24, smoothing_length: 32, viscosity: 40,
        gravity: 48,
    });
    pin!(BoundaryLayoutC, size 48, {
        size: 0, layers: 4, first_layer_depth: 8, joins_sums: 16, pair_forces: 20, force_range: 24, ghost_state: 32,
        approach_mirror: 40,
    });
    pin!(PairBatch, size 32, { size: 0, n: 8, perpendicular: 16, tangential: 24 });
    pin!(GhostBatch, size 88, {
        size: 0, n: 8, shepard_density: 16, corrected_density: 24, density_gradient: 32, kernel_sum: 40,
        determinant: 48, wall_offset: 56, ghost_position: 64, normal: 72, wall_velocity: 80,
    });
    pin!(PluginDescriptor, size 112, {
        abi_version: 0, size: 4, role: 8, name: 16, description: 32, create: 48, destroy: 56, pressure: 64,
        layout: 72, wall_acceleration: 80, setting_keys: 88, setting_key_count: 96, wall_density: 104,
    });
}

#[cfg(target_pointer_width = "64")]
mod version_1 {
    use crate::v1::{BoundaryLayoutC, Environment, PairBatch, PluginDescriptor, Setting};

    pin!(Setting, size 48, { key: 0, kind: 16, number: 24, word: 32 });
    pin!(Environment, size 48, {
        size: 0, dimension: 4, density: 8, sound_speed: 16, spacing: 24, smoothing_length: 32, viscosity: 40,
    });
    pin!(BoundaryLayoutC, size 32, { layers: 0, first_layer_depth: 8, joins_sums: 16, pair_forces: 20, force_range: 24 });
    pin!(PairBatch, size 24, { n: 0, perpendicular: 8, tangential: 16 });
    pin!(PluginDescriptor, size 112, {
        abi_version: 0, size: 4, role: 8, name: 16, description: 32, create: 48, destroy: 56, pressure: 64,
        layout: 72, wall_acceleration: 80, retired_images: 88, setting_keys: 96, setting_key_count: 104,
    });
}
