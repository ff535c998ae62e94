//! Reading and writing a struct whose other side may have been built with fewer or more fields:
//! only whole fields cross, never part of one.
//!
//! Every growable ABI struct states how many bytes of it the writer knew (`size`). Copying that
//! many bytes, as version 1 did, can stop inside a field: a declared size of 12 over a struct
//! whose pointer starts at byte 8 would copy half a pointer. Here each struct lists where its
//! fields end ([`AppendOnly::FIELD_ENDS`]), and a read or write rounds the declared size down to
//! the end of the last whole field; the fields after it keep the reader's default ("absent").

/// A `#[repr(C)]` struct that only ever grows by appending fields, with the end offset of each
/// field in declaration order. Implement it with [`append_only!`](crate::append_only), which
/// computes the ends with `offset_of!` and the fields' own sizes.
///
/// # Safety
/// `FIELD_ENDS` are the true end offsets of the struct's fields, ascending, and any prefix of
/// whole fields copied over a valid value leaves a valid value (plain numbers, raw pointers,
/// `Option<fn>`: no references, no enums with invalid bit patterns).
pub unsafe trait AppendOnly: Copy {
    /// Where each field ends (its offset plus its size), in declaration order.
    const FIELD_ENDS: &'static [usize];
}

/// Implements [`AppendOnly`] for a struct from the list of its fields, in declaration order, and
/// checks at compile time that the list is ascending and reaches the struct's last field.
///
/// ```ignore
/// append_only!(Environment { size, dimension, density, sound_speed, spacing, smoothing_length, viscosity });
/// ```
#[macro_export]
macro_rules! append_only {
    ($ty:ty { $($field:ident),+ $(,)? }) => {
        // SAFETY: the ends come from `offset_of!` and each field's own type, and the check
        // below refuses a list that is out of order or leaves out the last field; the ABI
        // structs hold plain data only.
        unsafe impl $crate::AppendOnly for $ty {
            const FIELD_ENDS: &'static [usize] =
                &[$(::std::mem::offset_of!($ty, $field) + $crate::field_size(|s: &$ty| &s.$field)),+];
        }
        const _: () = $crate::check_field_ends::<$ty>();
    };
}

/// The size of the field a projection `|s| &s.field` points at (for [`append_only!`]).
#[doc(hidden)]
pub const fn field_size<T, F>(_project: fn(&T) -> &F) -> usize {
    std::mem::size_of::<F>()
}

/// Compile-time check of an [`AppendOnly`] list: ascending, and the last end is the struct's size
/// up to its trailing padding (so a field forgotten at the end does not go unnoticed).
#[doc(hidden)]
pub const fn check_field_ends<T: AppendOnly>() {
    let ends = T::FIELD_ENDS;
    assert!(!ends.is_empty(), "an append-only struct lists its fields");
    let mut i = 1;
    while i < ends.len() {
        assert!(ends[i - 1] < ends[i], "fields listed out of declaration order");
        i += 1;
    }
    let last = ends[ends.len() - 1];
    assert!(
        last.next_multiple_of(std::mem::align_of::<T>()) == std::mem::size_of::<T>(),
        "the field list does not reach the struct's last field"
    );
}

/// How many bytes of `T` a writer that declared `declared_size` bytes wrote in whole fields: the
/// end of the last field that ends within `min(declared_size, size_of::<T>())`, or 0.
pub fn whole_fields_len<T: AppendOnly>(declared_size: usize) -> usize {
    let room = declared_size.min(std::mem::size_of::<T>());
    T::FIELD_ENDS.iter().copied().take_while(|&end| end <= room).last().unwrap_or(0)
}

/// Copies the whole fields of `*src` that lie within `declared_size` bytes over `into`; fields the
/// writer did not know (beyond its size, or cut by it) keep `into`'s values. Returns the number
/// of bytes copied.
///
/// # Safety
/// `src` points to at least `min(declared_size, size_of::<T>())` readable bytes (no alignment is
/// needed).
pub unsafe fn read_whole_fields<T: AppendOnly>(src: *const T, declared_size: usize, into: &mut T) -> usize {
    let n = whole_fields_len::<T>(declared_size);
    // SAFETY: the caller vouches for `n` readable bytes; `into` is a valid, distinct `T`, and
    // `T: AppendOnly` promises that whole fields copied over it keep it valid.
    unsafe { std::ptr::copy_nonoverlapping(src.cast::<u8>(), (into as *mut T).cast::<u8>(), n) };
    n
}

/// Writes the whole fields of `value` that fit in `room` bytes to `dst`, the reader's struct of
/// `room` bytes: the writer's half of [`read_whole_fields`], for structs a plugin fills in for
/// the host. Returns the number of bytes written.
///
/// # Safety
/// `dst` points to at least `min(room, size_of::<T>())` writable bytes that nothing else uses
/// during the call (no alignment is needed).
pub unsafe fn write_whole_fields<T: AppendOnly>(value: &T, dst: *mut T, room: usize) -> usize {
    let n = whole_fields_len::<T>(room);
    // SAFETY: the caller vouches for `n` writable bytes at `dst`, distinct from `value`.
    unsafe { std::ptr::copy_nonoverlapping((value as *const T).cast::<u8>(), dst.cast::<u8>(), n) };
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Environment, PairBatch, PluginDescriptor};
    use std::mem::{offset_of, size_of};

    #[test]
    fn a_shorter_struct_leaves_later_fields_absent() {
        let written = Environment { density: 1000.0, sound_speed: 24.0, ..Environment::EMPTY };
        let mut read = Environment::EMPTY;
        let up_to_density = offset_of!(Environment, sound_speed);
        assert_eq!(unsafe { read_whole_fields(&written, up_to_density, &mut read) }, up_to_density);
        assert_eq!(read.density, 1000.0);
        assert!(read.sound_speed.is_nan());
    }

    #[test]
    fn a_size_that_ends_mid_pointer_drops_the_whole_pointer() {
        let values = [1.0, 2.0];
        let written =
            PairBatch { n: 2, perpendicular: values.as_ptr(), tangential: values.as_ptr(), ..PairBatch::EMPTY };
        let mut read = PairBatch::EMPTY;
        // Four bytes into `perpendicular`: a byte copy would leave half a pointer behind.
        let mid_pointer = offset_of!(PairBatch, perpendicular) + 4;
        let copied = unsafe { read_whole_fields(&written, mid_pointer, &mut read) };
        assert_eq!(copied, offset_of!(PairBatch, n) + size_of::<usize>());
        assert_eq!(read.n, 2);
        assert!(read.perpendicular.is_null() && read.tangential.is_null());
    }

    #[test]
    fn a_longer_writer_is_read_up_to_the_readers_own_fields() {
        let written = Environment { density: 998.0, viscosity: 1e-3, ..Environment::EMPTY };
        let mut read = Environment::EMPTY;
        let copied = unsafe { read_whole_fields(&written, 4096, &mut read) };
        assert_eq!((copied, read.density, read.viscosity), (size_of::<Environment>(), 998.0, 1e-3));
    }

    #[test]
    fn a_size_inside_the_header_copies_nothing_past_it() {
        assert_eq!(whole_fields_len::<Environment>(3), 0);
        assert_eq!(whole_fields_len::<Environment>(4), 4);
        // The descriptor's header is `abi_version` then `size`, 8 bytes.
        assert_eq!(whole_fields_len::<PluginDescriptor>(8), 8);
        assert_eq!(whole_fields_len::<PluginDescriptor>(offset_of!(PluginDescriptor, name) + 15), 12);
    }

    #[test]
    fn a_write_fills_only_the_readers_room() {
        let value = Environment { dimension: 3, density: 1000.0, ..Environment::EMPTY };
        let mut room = [0xAA_u8; size_of::<Environment>()];
        let n = offset_of!(Environment, sound_speed);
        assert_eq!(unsafe { write_whole_fields(&value, room.as_mut_ptr().cast(), n) }, n);
        assert_eq!(f64::from_ne_bytes(room[8..16].try_into().unwrap()), 1000.0);
        assert!(room[n..].iter().all(|&b| b == 0xAA), "nothing written past the room");
    }
}
