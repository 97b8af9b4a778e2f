//! The `quadrant` command: the command line over the library (`src/cli/`).

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    #[cfg(feature = "plot")]
    quiet_mesa_device_select();
    cli::main()
}

/// Mesa's implicit Vulkan layer "device_select" connects to Wayland to find the default
/// GPU and prints "XDG_RUNTIME_DIR is invalid" on a headless machine, which would break
/// the rule of one line per error. wgpu orders the adapters itself, so the layer is not
/// needed; a user's own setting wins.
#[cfg(feature = "plot")]
#[allow(unsafe_code, reason = "set_var before any other thread exists")]
fn quiet_mesa_device_select() {
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: called first thing in main, before any other thread exists, so no
        // thread can read the environment concurrently.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}
