#!/usr/bin/env bash
# figure_curves.sh BUILD STUDY WORK: each curve of Figs. 6 and 7 as paper-figures hands it to gnuplot
# (every ::FIRST::LAST of its long table) is exactly the rows of the wave its title names: every row
# of the range has that packing, S_q and sigma', the rows either side belong to other waves, and the
# figure has one curve per wave of its table. Fig. 5's traces, handed to gnuplot one sphere after
# the other, are its wave's line traces, and are removed once drawn. A copy of the study is drawn with
# a gnuplot that keeps its scripts and data.
set -euo pipefail
build=$1; study=$2; work=$3
rm -rf "$work"; mkdir -p "$work/bin" "$work/scripts"
cp -a "$study" "$work/study"
cat > "$work/bin/gnuplot" <<WRAP
#!/usr/bin/env bash
cp "\$1" "$work/scripts/\$(basename "\$1")"
cp "\$(dirname "\$1")"/*.traces.tmp "$work/scripts/" 2>/dev/null || true
exec /usr/bin/gnuplot "\$@"
WRAP
chmod +x "$work/bin/gnuplot"
PATH=$work/bin:$PATH "$build/paper-figures" --study "$work/study/study.toml" --dir "$work/study" > /dev/null
for fig in fig6 fig7; do
  script=$work/scripts/$fig.png.gp table=$work/study/$fig.csv
  [ -f "$script" ] || { echo "FAIL: no gnuplot script for $fig"; exit 1; }
  # one line per curve: FIRST LAST S_q_um sigma_MPa (the panel's packing from its title)
  grep -oE "set title '[a-z]+'|every ::[0-9]+::[0-9]+ using 4:5 [^']*'[^']*'" "$script" |
    sed -E "s/set title '([a-z]+)'/panel \1/; s/every ::([0-9]+)::([0-9]+) using 4:5 .*title '([0-9.]+) \{\/Symbol m\}m, ([0-9.]+) MPa'/\1 \2 \3 \4/" > "$work/$fig.curves"
  awk -F, -v fig="$fig" -v curves="$work/$fig.curves" '
    NR > 1 { row = NR - 2; key[row] = $1 "," $2 "," $3; p[row] = $1; q[row] = $2; s[row] = $3
             if (!(key[row] in seen)) { seen[key[row]] = 1; waves++ } }
    END {
      while ((getline line < curves) > 0) {
        split(line, c, " ")
        if (c[1] == "panel") { panel = c[2]; continue }
        first = c[1]; last = c[2]; n++
        for (r = first; r <= last; r++)
          if (key[r] != key[first]) { printf "FAIL: %s row %d is %s, not %s\n", fig, r, key[r], key[first]; exit 1 }
        if ((first > 0 && key[first - 1] == key[first]) || ((last + 1) in key && key[last + 1] == key[first])) {
          printf "FAIL: %s curve %s [%d, %d] is not all of its rows\n", fig, key[first], first, last; exit 1 }
        if (p[first] != panel || q[first] * 1e6 - c[3] > 1e-9 || c[3] - q[first] * 1e6 > 1e-9 ||
            s[first] / 1e6 - c[4] > 1e-9 || c[4] - s[first] / 1e6 > 1e-9) {
          printf "FAIL: %s curve %s (panel %s) has the title %s um, %s MPa\n", fig, key[first], panel, c[3], c[4]; exit 1 }
      }
      if (n != waves) { printf "FAIL: %s has %d curves for %d waves\n", fig, n, waves; exit 1 }
      printf "%s: %d curves, each all the rows of the wave its title names\n", fig, n
    }' "$table"
done
# Fig. 5: each panel's data (one block per sphere) is its wave's line_traces.csv, column by column
packing=$(grep -oE "set title '[a-z]+, S_q" "$work/scripts/fig5.png.gp" | head -1 | sed -E "s/set title '([a-z]+),.*/\1/")
sigma=$("$build/study-plan" get "$work/study/study.toml" stress.mean | cut -d' ' -f1)
roughness=$("$build/study-plan" get "$work/study/study.toml" particles.roughness)
panel=0
for q in $(echo "$roughness" | tr ' ' '\n' | sort -g | sed -n '1p;$p'); do
  data=$work/scripts/fig5.$panel.traces.tmp wide=$work/study/waves/${packing}_Sq${q}_sigma${sigma}.line_traces.csv
  [ -f "$data" ] && [ -f "$wide" ] || { echo "FAIL: fig5 panel $panel: no data ($data) or traces ($wide)"; exit 1; }
  grep -q "$(basename "$data")" "$work/scripts/fig5.png.gp" || { echo "FAIL: fig5's script does not draw $data"; exit 1; }
  awk -F, -v wide="$wide" '
    BEGIN { while ((getline line < wide) > 0) { n = split(line, c, ","); if (rows++ == 0) { cols = n; continue }
            for (k = 1; k <= n; k++) v[rows - 2, k] = c[k] } rows--; r = 0; block = 0 }
    NR == 1 { next }
    $0 == "" { block++; r = 0; next }
    { if (($1 - v[r, 1]) ^ 2 > 1e-16 * v[r, 1] ^ 2 + 1e-30 || ($2 - v[r, block + 2]) ^ 2 > 1e-16 * v[r, block + 2] ^ 2 + 1e-30) {
        printf "FAIL: %s block %d row %d: %s, %s against %s, %s\n", FILENAME, block, r, $1, $2, v[r, 1], v[r, block + 2]; bad = 1; exit 1 }
      r++ }
    END { if (bad) exit 1
          if (block != cols - 1) { printf "FAIL: %s has %d traces, the wave %d\n", FILENAME, block, cols - 1; exit 1 }
          printf "fig5 panel: %d traces of %d samples, the wave'"'"'s own\n", block, rows }' "$data"
  panel=$((panel + 1))
done
if ls "$work/study/"*.traces.tmp > /dev/null 2>&1; then echo "FAIL: fig5's data left in the study folder"; exit 1; fi
echo "fig5: its data removed once drawn"
