# Shared helpers of the driver scripts (sourced). ROOT, BUILD and DECKS point into the checkout.
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${LIGGGHTS_ROUGH_BUILD:-$ROOT/build}
DECKS=$ROOT/decks

die() { echo "$(basename "$0"): $*" >&2; exit 2; }

# child COMMAND...: runs COMMAND so that it cannot outlive this script: it gets SIGTERM when the script
# ends, whatever ended it (SIGKILL included; util-linux setpriv --pdeathsig).
child() { setpriv --pdeathsig TERM -- "$@"; }

# safe_path OPTION PATH: LIGGGHTS splits its input lines at spaces and reads quotes, '$', '&' and '#'
# itself, so a path it is given must be plain; anything else is refused before a run starts.
safe_path() {
  [[ $2 =~ ^[A-Za-z0-9_./+=,:@%~-]+$ ]] ||
    die "$1 '$2': paths with spaces, quotes or shell characters cannot be passed to LIGGGHTS (its input language splits them); use letters, digits and . _ - + / only"
}

# run_liggghts NP LOG DECK [-var ...]: serial for NP = 1, otherwise mpirun with LIGGGHTS' own domain
# decomposition. Output goes to LOG.screen; on failure the LIGGGHTS error is shown and the script stops.
# Open MPI's start, a cost of every LIGGGHTS run (the paper-fit preset starts about 110): its default
# messaging-layer selection first initialises UCX, which probes the network devices and, on a machine
# without them, is refused ("PML ucx cannot be selected") for ob1, shared memory between the ranks;
# asking for ob1 saves those 0.2 s and changes no number (the runs are ob1 either way; wave records
# identical to the byte). A serial run is an isolated singleton: no orted daemon to spawn. Both are
# defaults only: a user's own OMPI_MCA_pml (ucx across InfiniBand nodes, say) or
# OMPI_MCA_ess_singleton_isolated is kept.
run_liggghts() {
  local np=$1 log=$2 deck=$3; shift 3
  local cmd=("$BUILD/liggghts-rough" -in "$deck" -log "$log" -echo none -var deckdir "$DECKS" "$@")
  local mpi=(OMPI_MCA_pml="${OMPI_MCA_pml:-ob1}" OMPI_MCA_ess_singleton_isolated="${OMPI_MCA_ess_singleton_isolated:-1}")
  if [ "$np" -gt 1 ]; then
    cmd=(mpirun --allow-run-as-root --oversubscribe -np "$np" "${cmd[@]}")
  fi
  if ! child env "${mpi[@]}" "${cmd[@]}" > "$log.screen" 2>&1; then
    echo "LIGGGHTS failed ($deck), see $log:" >&2
    grep -E "ERROR" "$log.screen" "$log" 2>/dev/null | head -3 >&2 || tail -5 "$log.screen" >&2
    exit 1
  fi
}

# csv_value FILE.csv COLUMN: that column of the first data row of a one-header CSV file
csv_value() { awk -F, -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i } NR == 2 && k { print $k }' "$1"; }

# velocity_of RUN METHOD: the velocity of METHOD (p-p, dl-dt, xcorr) in RUN.velocity.csv, empty without an answer
velocity_of() {
  awk -F, -v m="$2" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["method"] == m && $c["status"] == "ok" { print $c["V_m_per_s"] }' "$1.velocity.csv"
}

# with_display COMMAND...: COMMAND with an X display for OpenGL rendering: the user's (DISPLAY), else a
# virtual one (xvfb-run, Debian's xvfb).
with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; return; fi
  command -v xvfb-run > /dev/null || die "no display and no xvfb-run to render $*: bash scripts/install-deps.sh installs xvfb"
  # (two runs starting at once may pick the same free display; the second then tries again)
  local attempt
  for attempt in 1 2 3; do
    xvfb-run -a -s "-screen 0 1920x1080x24" "$@" && return 0
    [ "$attempt" -lt 3 ] && sleep 1
  done
  return 1
}

# stamp: each line of stdin with the time and the machine's 1-minute load beside it (a long run's log:
# a part that ran beside other work shows a load above its ranks', so its wall time can be read back)
stamp() {
  local line load _
  while IFS= read -r line; do
    read -r load _ < /proc/loadavg
    printf '%(%Y-%m-%dT%H:%M:%S)T load %s | %s\n' -1 "$load" "$line"
  done
}
