//! Batch extraction: many maps at once, in parallel, with the memory of the maps in flight
//! bounded by a budget rather than by their number. Each map's memory is estimated from its
//! header before it is decoded ([`crate::input::dimensions`]); a map larger than the whole budget
//! runs alone. One failing map does not stop the others.

use crate::error::Result;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Instant;

/// Bytes a map needs per texel while it is converted: the decoded RGB floats (12), component
/// labels (4), the light mask (1) and clustering state for texels above τ (up to 40), rounded up.
/// It holds for `--measure` and the overlay too, which come once the clustering's state is gone:
/// the metrics hold a direction and an energy per texel (16), the overlay an owner per texel (4).
/// Measured peaks of an 8K map (`/usr/bin/time -v`, a PFM file): 0.84–0.88 GiB, 0.85–0.87 GiB
/// with the overlay, 1.06–1.07 GiB with --measure, 1.08–1.11 GiB with both, against an estimate of
/// 2.5 GiB; a 16K map peaks at 3.0–3.1 GiB (reading it), 3.9 GiB with --measure.
pub const BYTES_PER_TEXEL: u64 = 64;

/// Bytes of the clustering's working set, whatever the map's size: three candidate partitions
/// of at most a 1024 × 512 grid of points (crate::pipeline::WORKING_WIDTH), each point with its
/// direction, weights, distances and cell (measured peak: 114 MiB for a 1K map in all, against
/// an estimate of about 130 MiB).
pub const WORKING_SET: u64 = 96 << 20;

/// Estimated peak memory of converting the map at `path` read with `options`: its texels times
/// [`BYTES_PER_TEXEL`], plus the clustering's [`WORKING_SET`] and the file's bytes (held while
/// decoding).
pub fn estimate(path: &Path, options: &crate::input::LoadOptions) -> u64 {
    let file = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
    let texels = crate::input::dimensions(path, options).map(|(w, h)| w as u64 * h as u64).unwrap_or(0);
    file + texels * BYTES_PER_TEXEL + WORKING_SET
}

/// A counting semaphore of bytes.
pub struct MemoryBudget {
    limit: u64,
    used: Mutex<u64>,
    freed: Condvar,
}

impl MemoryBudget {
    /// A budget of `limit` bytes.
    pub fn new(limit: u64) -> Self {
        MemoryBudget { limit, used: Mutex::new(0), freed: Condvar::new() }
    }

    /// Waits until `bytes` fit (or nothing else runs, for a request larger than the budget)
    /// and takes them; returns what was taken, for [`MemoryBudget::release`].
    pub fn acquire(&self, bytes: u64) -> u64 {
        let bytes = bytes.min(self.limit);
        let mut used = self.used.lock().expect("budget lock");
        while *used > 0 && *used + bytes > self.limit {
            used = self.freed.wait(used).expect("budget lock");
        }
        *used += bytes;
        bytes
    }

    /// Gives back what [`MemoryBudget::acquire`] took.
    pub fn release(&self, bytes: u64) {
        *self.used.lock().expect("budget lock") -= bytes;
        self.freed.notify_all();
    }

    /// Bytes taken now.
    pub fn in_use(&self) -> u64 {
        *self.used.lock().expect("budget lock")
    }
}

/// The outcome of one map.
#[derive(Debug)]
pub struct Outcome<T> {
    /// The map.
    pub map: PathBuf,
    /// What the work returned.
    pub result: Result<T>,
    /// Wall-clock seconds it took, waiting for memory excluded.
    pub seconds: f64,
}

/// Runs `work` on every map with `workers` threads under `budget`; outcomes in input order.
pub fn run<T: Send>(
    maps: &[PathBuf],
    workers: usize,
    budget: &MemoryBudget,
    estimate: &(dyn Fn(&Path) -> u64 + Sync),
    work: &(dyn Fn(&Path) -> Result<T> + Sync),
) -> Vec<Outcome<T>> {
    let next = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<Outcome<T>>>> = Mutex::new((0..maps.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..workers.clamp(1, maps.len().max(1)) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(map) = maps.get(i) else { break };
                let taken = budget.acquire(estimate(map));
                let start = Instant::now();
                let result = work(map);
                let seconds = start.elapsed().as_secs_f64();
                budget.release(taken);
                slots.lock().expect("slots lock")[i] = Some(Outcome { map: map.clone(), result, seconds });
            });
        }
    });
    slots.into_inner().expect("slots lock").into_iter().map(|o| o.expect("every map ran")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicU64;

    #[test]
    fn memory_in_flight_never_exceeds_the_budget() {
        let maps: Vec<PathBuf> = (0..24).map(|i| PathBuf::from(format!("map{i}"))).collect();
        let budget = MemoryBudget::new(100);
        let peak = AtomicU64::new(0);
        let estimate = |p: &Path| 10 + (p.to_string_lossy().len() as u64 * 7) % 50;
        let outcomes = run(&maps, 8, &budget, &estimate, &|_| {
            peak.fetch_max(budget.in_use(), Ordering::SeqCst);
            std::thread::sleep(std::time::Duration::from_millis(2));
            Ok(())
        });
        assert_eq!(outcomes.len(), 24);
        assert!(peak.load(Ordering::SeqCst) <= 100);
        assert_eq!(budget.in_use(), 0);
    }

    #[test]
    fn a_map_larger_than_the_budget_runs_alone() {
        let budget = MemoryBudget::new(100);
        let maps = vec![PathBuf::from("huge"), PathBuf::from("small")];
        let outcomes = run(&maps, 2, &budget, &|p: &Path| if p.ends_with("huge") { 1000 } else { 1 }, &|_| {
            assert!(budget.in_use() <= 100);
            Ok(())
        });
        assert!(outcomes.iter().all(|o| o.result.is_ok()));
    }
}
