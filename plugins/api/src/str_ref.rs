//! The borrowed string of the ABI. A frozen value type: two fields that every ABI version shares
//! unchanged, so it carries no `size` and never grows (a longer string type would be a new type).

/// A borrowed UTF-8 string: pointer and length in bytes, no terminating NUL. Null with length 0
/// is the empty string.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct StrRef {
    pub ptr: *const u8,
    pub len: usize,
}

impl StrRef {
    /// The empty string.
    pub const EMPTY: StrRef = StrRef { ptr: std::ptr::null(), len: 0 };

    /// Borrows `s`; the caller keeps `s` alive as long as the `StrRef` is read.
    pub const fn new(s: &str) -> StrRef {
        StrRef { ptr: s.as_ptr(), len: s.len() }
    }

    /// The string, or `None` when it is not valid UTF-8 (or null with a non-zero length).
    ///
    /// # Safety
    /// `ptr` must point to `len` readable bytes that outlive `'a` (or be null with `len == 0`).
    pub unsafe fn as_str<'a>(&self) -> Option<&'a str> {
        if self.len == 0 {
            return Some("");
        }
        if self.ptr.is_null() {
            return None;
        }
        // SAFETY: the caller vouches for `len` readable bytes at `ptr`.
        let bytes = unsafe { std::slice::from_raw_parts(self.ptr, self.len) };
        std::str::from_utf8(bytes).ok()
    }
}
