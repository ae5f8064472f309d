# Sourced by the bench/compare_*.sh benchmarks (two studies side by side): their options and their runs.
#   compare_options DEFAULT_OUT USAGE "$@"   sets np (2) and out from [--np N] [--out DIR]
#   compare_run NAME LABEL STUDY [study.sh flags ...]   runs STUDY into $out/NAME (log $out/NAME.txt)
compare_options() {
  local usage=$2; out=$1; np=2; shift 2
  while [ $# -gt 0 ]; do
    [ $# -ge 2 ] || die "option $1 needs a value"
    case $1 in
      --np) np=$2 ;; --out) out=$2 ;;
      *) die "unknown option $1 ($usage)" ;;
    esac
    shift 2
  done
  mkdir -p "$out"
}
compare_run() {
  local name=$1 label=$2 study=$3; shift 3
  echo "== $label ($(date +%T))"
  child bash "$ROOT/scripts/study.sh" "$study" --np "$np" --out "$out/$name" "$@" > "$out/$name.txt" 2>&1 ||
    die "$label failed (see $out/$name.txt)"
}
