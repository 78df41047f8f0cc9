//! The one export macro both shells declare their C functions with.

/// Declares exported FMI functions. It exists so that each function's name is written once, as
/// in the Reference FMUs' glue: the name is the C symbol and, as the constant `FUNCTION` in the
/// body, the name that the state-machine check and the error messages log.
///
/// The block starts with the version's instance handle and status types,
/// `[fmi2Component, fmi2Status]`. Then `fn name(args) in MASK => |inst| { body }` takes the
/// instance `c` as its first C argument and runs the body on it under
/// [`guard`](crate::instance::handles::guard), in the states of `MASK` (the body may also be
/// `unsafe { .. }`), and translates the core's [`Status`](crate::instance::Status) into the
/// version's; `fn name(args) -> T { body }` is declared as written. Either may be an
/// `unsafe fn`.
macro_rules! export {
    // A body in `unsafe { .. }`: as a block.
    (@ $v:tt $attrs:tt $unsafe:tt $name:ident($($arg:ident: $ty:ty),* $(,)?)
        in $mask:expr => |$inst:tt| unsafe { $($body:tt)* } $($rest:tt)*) => {
        export!(@ $v $attrs $unsafe $name($($arg: $ty),*) in $mask => |$inst| {
            unsafe { $($body)* }
        } $($rest)*);
    };
    // A body under `guard`: the instance first, then the function's own arguments.
    (@ [$handle:ty, $status:ty] $attrs:tt $unsafe:tt $name:ident($($arg:ident: $ty:ty),* $(,)?)
        in $mask:expr => |$inst:tt| $body:block $($rest:tt)*) => {
        export!(@ [$handle, $status] $attrs $unsafe $name(c: $handle, $($arg: $ty),*) -> $status {
            <$status>::from($crate::instance::handles::guard(c, FUNCTION, $mask, |$inst| $body))
        } $($rest)*);
    };
    // The export itself, then the next function.
    (@ $v:tt [$($attr:tt)*] [$($unsafe:tt)?] $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty
        $body:block $($rest:tt)*) => {
        $($attr)*
        #[unsafe(no_mangle)]
        pub $($unsafe)? extern "C" fn $name($($arg: $ty),*) -> $ret {
            const FUNCTION: &str = stringify!($name);
            $body
        }
        export!(@ $v $($rest)*);
    };
    // The next function: its doc comment, and whether it is `unsafe`.
    (@ $v:tt $(#[$attr:meta])* unsafe fn $($rest:tt)*) => {
        export!(@ $v [$(#[$attr])*] [unsafe] $($rest)*);
    };
    (@ $v:tt $(#[$attr:meta])* fn $($rest:tt)*) => { export!(@ $v [$(#[$attr])*] [] $($rest)*); };
    (@ $v:tt) => {};
    // The start: the version's handle and status types.
    ([$handle:ty, $status:ty] $($rest:tt)*) => { export!(@ [$handle, $status] $($rest)*); };
}

pub(crate) use export;
