# The rows of bench_engine's rates table (its only table of 15 columns; the waits, speed-up and
# per-bead-step tables also start their rows with "| bench-"). Without col: each row whole;
# with -v col=N: its N-th field (5: M particle-steps/s, 3: beads), spaces removed.
# Used by bench/peers/run_peers.sh, bench/paper_revolution.sh, bench/engine_table.sh and the
# bench smoke test.
BEGIN { FS = "|" }
NF == 17 && /^\| bench-/ {
  if (col == "") { print; next }
  f = $col
  gsub(/ /, "", f)
  print f
}
