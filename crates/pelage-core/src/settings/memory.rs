//! What a render will hold in memory, estimated before it is allocated, against what this process
//! may still have: its address-space limit (`ulimit -v`, RLIMIT_AS), its control group's memory
//! limit and the machine's available memory (Linux; elsewhere nothing is read and nothing refused).
//! A plan that cannot fit is refused in words that name the setting that shrinks it, instead of
//! failing inside an allocation: Rust aborts on a failed host allocation, and wgpu's buffers made
//! mapped panicked.

use crate::settings::config::Config;

/// Bytes a render holds per triangle of its mesh, host and device together (on a CPU adapter both
/// are this process's memory): the mesh, its seam-split vertices, the fur's per-vertex data, the
/// strands, the fins' edges and the GPU's copies. Measured on tori of 0.5 M and 2 M triangles
/// (`pelage render`, 64×48): peak address space 1.75 and 2.50 GiB, resident 0.48 and 1.26 GiB,
/// 510 and 525 bytes a triangle; rounded up.
const BYTES_PER_TRIANGLE: u64 = 560;

/// What starting a render costs before any of its data, measured the same way (the 9 k-triangle
/// torus): 1.3 GiB of address space (lavapipe's threads and code) and 0.26 GiB resident.
const STARTUP_ADDRESS_SPACE: u64 = 1_300 << 20;
const STARTUP_RESIDENT: u64 = 270 << 20;

/// One render's memory, bytes, by part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    /// The mesh and everything sized by its triangles.
    pub mesh: u64,
    /// The fur texture, the wetness mask and the picture's targets (host and device copies).
    pub textures: u64,
}

impl Footprint {
    /// A render of `triangles` as `config` says.
    pub fn of(config: &Config, triangles: u64) -> Footprint {
        let side = |n: u32| n as u64 * n as u64;
        let fur = side(config.fur.texture.size) * config.fur.layers.max(64) as u64 * 4 * 4 / 3;
        let mask = side(config.wetness.mask_size) * 16;
        let samples = config.output.msaa.max(1) as u64;
        let picture = config.output.width as u64 * config.output.height as u64 * (4 + 8 + 4) * samples;
        Footprint { mesh: triangles * BYTES_PER_TRIANGLE, textures: 2 * (fur + mask + picture) }
    }

    /// Both parts.
    pub fn total(&self) -> u64 {
        self.mesh + self.textures
    }
}

/// How much more memory this process may have, and which limit says so.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Headroom {
    /// Bytes of address space left under RLIMIT_AS, if it is set.
    pub address_space: Option<u64>,
    /// Bytes of memory left: the control group's limit and the machine's available memory, the
    /// smaller, if either is known.
    pub resident: Option<(u64, &'static str)>,
}

impl Headroom {
    /// Read from `/proc` and `/sys/fs/cgroup` (Linux); nothing elsewhere.
    pub fn now() -> Headroom {
        let read = |path: &str| std::fs::read_to_string(path).ok();
        let address_space = read("/proc/self/limits").and_then(|limits| {
            let limit = address_space_limit(&limits)?;
            let used = read("/proc/self/status").and_then(|s| status_kib(&s, "VmSize:")).unwrap_or(0);
            Some(limit.saturating_sub(used))
        });
        let cgroup = read("/sys/fs/cgroup/memory.max").and_then(|max| {
            let max: u64 = max.trim().parse().ok()?;
            let used: u64 = read("/sys/fs/cgroup/memory.current")?.trim().parse().ok()?;
            Some((max.saturating_sub(used), "its control group's memory.max"))
        });
        let machine = read("/proc/meminfo").and_then(|m| {
            let free = status_kib(&m, "MemAvailable:")? + status_kib(&m, "SwapFree:").unwrap_or(0);
            Some((free, "the machine's available memory and swap"))
        });
        let resident = [cgroup, machine].into_iter().flatten().min_by_key(|&(bytes, _)| bytes);
        Headroom { address_space, resident }
    }
}

/// The soft "Max address space" of `/proc/self/limits`, bytes; None where unlimited.
fn address_space_limit(limits: &str) -> Option<u64> {
    let line = limits.lines().find(|l| l.starts_with("Max address space"))?;
    line["Max address space".len()..].split_whitespace().next()?.parse().ok()
}

/// A `NAME: N kB` line of `/proc/self/status` or `/proc/meminfo`, bytes.
fn status_kib(text: &str, name: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with(name))?;
    Some(line[name.len()..].split_whitespace().next()?.parse::<u64>().ok()? * 1024)
}

/// "3.2 GiB", "540 MiB".
pub fn size(bytes: u64) -> String {
    match bytes as f64 / (1u64 << 30) as f64 {
        gib if gib >= 1.0 => format!("{gib:.1} GiB"),
        _ => format!("{} MiB", bytes >> 20),
    }
}

/// Refuses `footprint` where `room` cannot hold it: `what` names the mesh ("a 2000×2000-segment
/// torus"), `fix` the setting that shrinks it; `starting` adds the cost of starting the device (the
/// caller has not yet).
pub fn check(
    footprint: Footprint,
    room: Headroom,
    starting: bool,
    what: &str,
    fix: &str,
) -> Result<(), String> {
    let parts = format!(
        "{what}: {}; the fur texture, mask and picture: {}",
        size(footprint.mesh),
        size(footprint.textures)
    );
    let (space, resident) = match starting {
        true => (footprint.total() + STARTUP_ADDRESS_SPACE, footprint.total() + STARTUP_RESIDENT),
        false => (footprint.total(), footprint.total()),
    };
    let refuse = |need: u64, have: u64, limit: &str, startup_bytes: u64| {
        let startup = match starting {
            true => format!("; starting the renderer: {}", size(startup_bytes)),
            false => String::new(),
        };
        Err(format!(
            "this render needs about {} of memory ({parts}{startup}), but this process may have {} more ({limit}); {fix}",
            size(need),
            size(have)
        ))
    };
    if let Some(have) = room.address_space.filter(|&have| space > have) {
        return refuse(space, have, "its address-space limit, ulimit -v", STARTUP_ADDRESS_SPACE);
    }
    if let Some((have, limit)) = room.resident.filter(|&(have, _)| resident > have) {
        return refuse(resident, have, limit, STARTUP_RESIDENT);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_are_read_from_proc_as_linux_writes_them() {
        let limits = "Limit                     Soft Limit           Hard Limit           Units     \n\
                      Max address space         4096000000           unlimited            bytes     \n";
        assert_eq!(address_space_limit(limits), Some(4_096_000_000));
        assert_eq!(address_space_limit(&limits.replace("4096000000", "unlimited")), None);
        assert_eq!(status_kib("VmPeak:\t 100 kB\nVmSize:\t  2048 kB\n", "VmSize:"), Some(2048 * 1024));
    }

    #[test]
    fn a_plan_past_the_headroom_is_refused_naming_the_limit_and_the_fix() {
        let config = Config::default();
        let big = Footprint::of(&config, 8_000_000);
        let room = Headroom { address_space: Some(3 << 30), resident: Some((20 << 30, "the machine's")) };
        let said =
            check(big, room, true, "a 2000×2000-segment torus", "lower torus.major_segments").unwrap_err();
        assert!(said.contains("ulimit -v") && said.contains("lower torus.major_segments"), "{said}");
        assert!(said.contains("a 2000×2000-segment torus: 4.2 GiB") && !said.contains('\n'), "{said}");
        let small = Footprint::of(&config, 9_360);
        assert!(check(small, room, true, "the torus", "").is_ok());
        let tight = Headroom { address_space: None, resident: Some((100 << 20, "memory.max")) };
        assert!(check(small, tight, true, "the torus", "").unwrap_err().contains("(memory.max)"));
        assert!(check(big, Headroom { address_space: None, resident: None }, true, "", "").is_ok());
    }
}
