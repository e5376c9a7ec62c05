#pragma once
// How the process allocates large blocks (the contact lists, the bead arrays). glibc's malloc
// raises its mmap threshold each time a large block is freed, so after the first list
// builds the big vectors come from the heap, where freed space is kept and fragments: the
// resident size of a 36,088-bead run was 80 MiB against a live heap of 51 MB. A fixed
// threshold of 1 MiB makes every block of at least that size its own mapping, returned to
// the system when freed (peak resident 62 MiB in the same run, the same speed, since the
// list builds no longer allocate; docs/performance.md, "Memory").
//
// Process-wide, so applied once; Simulation's constructor calls it. It leaves the setting
// alone where the user chose one (MALLOC_MMAP_THRESHOLD_ or a glibc.malloc tunable in
// GLIBC_TUNABLES), and does nothing without glibc.
namespace tumble {

// Returns whether the threshold was set by this call (false: already done, chosen by the
// user, or not glibc).
bool use_fixed_mmap_threshold();

inline constexpr int kLargeBlockBytes = 1 << 20;

}  // namespace tumble
