//! Status codes and messages: the panic guard every exported function runs its body in, the
//! caller-provided error buffer, and checked views of the caller's arrays.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::{STATUS_BAD_SETTINGS, STATUS_FAILED, STATUS_OK, STATUS_PANICKED};

/// Bytes of message an [`ErrorBuf`] holds; longer messages are cut at a character boundary.
pub const ERROR_CAPACITY: usize = 1024;

/// A caller-provided buffer for the message of a failed call: UTF-8 bytes and their length.
#[repr(C)]
#[derive(Clone)]
pub struct ErrorBuf {
    pub len: usize,
    pub bytes: [u8; ERROR_CAPACITY],
}

impl Default for ErrorBuf {
    fn default() -> Self {
        ErrorBuf::new()
    }
}

impl ErrorBuf {
    /// An empty buffer.
    pub const fn new() -> Self {
        ErrorBuf { len: 0, bytes: [0; ERROR_CAPACITY] }
    }

    /// Stores `message`, cut to [`ERROR_CAPACITY`] bytes at a character boundary.
    pub fn write(&mut self, message: &str) {
        let mut end = message.len().min(ERROR_CAPACITY);
        while !message.is_char_boundary(end) {
            end -= 1;
        }
        self.bytes[..end].copy_from_slice(&message.as_bytes()[..end]);
        self.len = end;
    }

    /// The stored message (lossy if a plugin wrote invalid UTF-8).
    pub fn message(&self) -> String {
        String::from_utf8_lossy(&self.bytes[..self.len.min(ERROR_CAPACITY)]).into_owned()
    }
}

impl std::fmt::Debug for ErrorBuf {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_tuple("ErrorBuf").field(&self.message()).finish()
    }
}

/// Why a plugin call failed: a status code and a message for the error buffer.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub status: i32,
    pub message: String,
}

impl Failure {
    /// [`STATUS_FAILED`] with `message`.
    pub fn failed(message: impl Into<String>) -> Self {
        Failure { status: STATUS_FAILED, message: message.into() }
    }

    /// [`STATUS_BAD_SETTINGS`] with `message`.
    pub fn bad_settings(message: impl Into<String>) -> Self {
        Failure { status: STATUS_BAD_SETTINGS, message: message.into() }
    }
}

/// Runs `body`, catching any panic, and returns the status for the caller: [`STATUS_OK`], the
/// failure's status (its message written to `err`), or [`STATUS_PANICKED`] with the panic message.
/// Every exported plugin function is one call of this.
///
/// # Safety
/// `err` is null or points to a writable [`ErrorBuf`] that nothing else uses during the call.
pub unsafe fn guard(err: *mut ErrorBuf, body: impl FnOnce() -> Result<(), Failure>) -> i32 {
    let (status, message) = match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => return STATUS_OK,
        Ok(Err(failure)) => (failure.status, failure.message),
        Err(payload) => (STATUS_PANICKED, format!("panicked: {}", panic_message(payload.as_ref()))),
    };
    // SAFETY: the caller vouches that `err` is null or valid and unshared.
    if let Some(buf) = unsafe { err.as_mut() } {
        buf.write(&message);
    }
    if status == STATUS_OK {
        STATUS_FAILED // a failure must never read as success
    } else {
        status
    }
}

fn panic_message(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(no message)"
    }
}

/// The caller's input array of `n` values, or a failure when it is null with `n > 0`.
///
/// # Safety
/// A non-null `ptr` points to `n` readable `f64` that outlive `'a` and are not written meanwhile.
pub unsafe fn input<'a>(ptr: *const f64, n: usize) -> Result<&'a [f64], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Failure::failed(format!("null input array for {n} values")));
    }
    // SAFETY: non-null, and the caller vouches for `n` readable values.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// The caller's output array of `n` values, or a failure when it is null with `n > 0`.
///
/// # Safety
/// A non-null `ptr` points to `n` writable `f64` that outlive `'a` and nothing else touches.
pub unsafe fn output<'a>(ptr: *mut f64, n: usize) -> Result<&'a mut [f64], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(Failure::failed(format!("null output array for {n} values")));
    }
    // SAFETY: non-null, and the caller vouches for `n` writable, unshared values.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guard_turns_a_panic_into_a_status_and_message() {
        let mut err = ErrorBuf::new();
        let status = unsafe { guard(&mut err, || panic!("boom {}", 7)) };
        assert_eq!(status, STATUS_PANICKED);
        assert_eq!(err.message(), "panicked: boom 7");
    }

    #[test]
    fn guard_passes_a_failure_through() {
        let mut err = ErrorBuf::new();
        let status = unsafe { guard(&mut err, || Err(Failure::bad_settings("no"))) };
        assert_eq!(status, STATUS_BAD_SETTINGS);
        assert_eq!(err.message(), "no");
        assert_eq!(unsafe { guard(&mut err, || Ok(())) }, STATUS_OK);
    }

    #[test]
    fn long_messages_are_cut_at_a_character_boundary() {
        let mut err = ErrorBuf::new();
        let long = "é".repeat(ERROR_CAPACITY);
        err.write(&long);
        assert_eq!(err.len, ERROR_CAPACITY);
        assert_eq!(err.message().chars().count(), ERROR_CAPACITY / 2);
    }
}
