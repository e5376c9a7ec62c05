# The rounds of a bench_engine run split by the two CPUs' distance.
#
# bench_engine measures the round trip of one cache line between the first two CPUs right
# before each team's measurement (bench/LineRoundTrip.hpp) and prints the rounds' round trips
# next to the rounds' speed-ups. On the development VM the host puts the two virtual CPUs near
# each other (a round trip of 80-230 ns) or apart (500-750 ns) and moves them every minute or
# so, and the small beds' 2-thread speed-up follows (docs/performance.md, "The two CPUs'
# distance"). For every row of the speed-up table this prints the median speed-up of the near
# rounds and of the far rounds, with their ranges and counts.
#
# Usage: bench_engine ... --threads 1,2 --one-thread-cpus 0,1 | awk -f bench/speedup_by_distance.awk
#        [-v near=NS] [-v far=NS]   (near: a round trip below this, default 300; far: above this, default 400)
BEGIN {
  FS = "|"
  if (near == "") near = 300
  if (far == "") far = 400
  if (near + 0 > far + 0) { print "speedup_by_distance.awk: near must not exceed far" > "/dev/stderr"; bad = 1; exit 2 }
}
function median(v, n,    i, j, t) {  # sorts v[1..n] in place
  for (i = 2; i <= n; ++i) { t = v[i]; for (j = i - 1; j >= 1 && v[j] > t; --j) v[j + 1] = v[j]; v[j + 1] = t }
  return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
}
function summary(v, n) {
  if (n == 0) return "-"
  median(v, n)
  return sprintf("%.3f (%.3f-%.3f)", median(v, n), v[1], v[n])
}
/^\| scene \|/ { in_table = index($0, "the rounds' CPU round trips") > 0 && index($0, "speed-up against") > 0; next }
!/^\|/ { in_table = 0; next }
in_table && /^\| bench-/ {
  ns = split($(NF - 2), s, " ")
  nt = ($(NF - 1) ~ /-/) ? 0 : split($(NF - 1), t, " ")
  if (nt != ns) { printf "speedup_by_distance.awk: %s: %d speed-ups against %d round trips\n", $2, ns, nt > "/dev/stderr"; bad = 1; exit 1 }
  nn = nf = 0
  delete a; delete b
  for (k = 1; k <= ns; ++k) {
    if (t[k] + 0 < near + 0) a[++nn] = s[k]
    else if (t[k] + 0 > far + 0) b[++nf] = s[k]
  }
  if (!rows++) {
    print "| scene | beads | threads | skin mm | near rounds | speed-up, near (median, range) | far rounds | speed-up, far (median, range) | between |"
    print "|---|---|---|---|---|---|---|---|---|"
  }
  gsub(/^ +| +$/, "", $2); gsub(/^ +| +$/, "", $3); gsub(/^ +| +$/, "", $4); gsub(/^ +| +$/, "", $5)
  printf "| %s | %s | %s | %s | %d | %s | %d | %s | %d |\n", $2, $3, $4, $5, nn, summary(a, nn), nf, summary(b, nf), ns - nn - nf
}
END {
  if (bad) exit bad
  if (!rows) { print "speedup_by_distance.awk: no speed-up table with round trips (bench_engine with --threads 1,2 and --one-thread-cpus, on 2 CPUs or more)" > "/dev/stderr"; exit 1 }
}
