#!/usr/bin/env bash
# Builds the libFuzzer targets (in the san tree: clang, ASan + UBSan) and runs each for
# SECONDS (default 60) on a working copy of its seed corpus fuzz/corpus/<target>/, then
# prints executions per second, corpus size and findings per target (docs/robustness.md).
# Usage: scripts/checks/fuzz.sh [SECONDS] [TARGET...]   (targets: nrrd nhdr nifti ... scene animation)
# Crashes are written to build/san/fuzz/artifacts/<target>/; the exit status is 1 if any,
# except for the targets in FOCAL_FUZZ_KNOWN (default: dicom), whose findings are inside
# Debian's GDCM (assertions on malformed meta headers, docs/robustness.md) and are reported
# without failing the run. FOCAL_FUZZ_KNOWN= (empty) makes every finding fatal.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(nrrd nhdr nifti nifti_gz metaimage raw dicom scene paraview_preset animation)
fi

tree=build/san
if [ ! -f "$tree/build.ninja" ]; then
  configure_log=$(cmake --preset san 2>&1) || { echo "$configure_log"; exit 1; }
fi
cmake --build --preset fuzz

# Leaks inside ITK that focal cannot prevent (each documented in fuzz/lsan.supp and
# docs/robustness.md); any other leak is still a finding.
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

known=" ${FOCAL_FUZZ_KNOWN-dicom} "
work=$tree/fuzz/run
mkdir -p "$work"
failed=0
summary=()
for t in "${targets[@]}"; do
  corpus="$work/corpus/$t"
  artifacts="$tree/fuzz/artifacts/$t/"
  rm -rf "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  log="$work/$t.log"
  # The working corpus grows across runs (libFuzzer adds inputs that reach new code); the
  # committed seeds stay read-only.
  set +e
  "./$tree/fuzz/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=2560 -malloc_limit_mb=256 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" "fuzz/corpus/$t" > "$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  files=$(find "$corpus" -type f | wc -l)
  bytes=$(du -sb "$corpus" | cut -f1)
  crashes=$(find "$artifacts" -type f | wc -l)
  status=ok
  if [ $rc -ne 0 ]; then
    if [[ "$known" == *" $t "* ]]; then
      status="known finding (exit $rc, FOCAL_FUZZ_KNOWN)"
    else
      status="FINDING (exit $rc)"
      failed=1
    fi
    grep -E "ERROR: |SUMMARY: |focal fuzz finding|==[0-9]+==|#[0-9]+ 0x" "$log" | head -30 || true
    tail -5 "$log"
  fi
  summary+=("$(printf '%-16s %6ss %10s execs %8s/s %6s files %9s bytes %3s artifacts  %s' "$t" "$seconds" \
    "${execs:-?}" "${rate:-?}" "$files" "$bytes" "$crashes" "$status")")
done
echo
echo "fuzz summary (target, seconds, executions, execs/s, corpus, artifacts):"
printf '%s\n' "${summary[@]}"
exit $failed
