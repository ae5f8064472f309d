# Sourced by preparation_step.sh and compression_step.sh: what the planner wrote for a stage, and the
# checks that a step fraction keeps the servo's protocol in physical time. Each check prints its line
# and returns non-zero when it fails.
# planned PREFIX KEY: the value of KEY in PREFIX.inputs.liggghts
planned() { awk -v k="$2" '$1 == "variable" && $2 == k { print $4 }' "$1.inputs.liggghts"; }
# scaled KEY FROM TO FACTOR: TO is FROM x FACTOR; the step to the planner's 3-digit rounding (0.5 %),
# a number of steps to one step
scaled() {
  awk -v k="$1" -v a="$2" -v b="$3" -v want="$4" 'BEGIN {
    r = b / a
    ok = (k == "dt") ? (r > want * 0.995 && r < want * 1.005) : (b >= int(a * want) - 1 && b <= a * want + 1)
    printf "%s: %s -> %s (ratio %.5f, expected %.5f) %s\n", k, a, b, r, want, ok ? "ok" : "WRONG"
    exit !ok }'
}
# step_recorded PREFIX FRACTION_REGEX: the manifest records the stage's step fraction
step_recorded() {
  grep -Eq "^preparation_step = $2" "$1.inputs.toml" && echo "ok: $(basename "$1")'s manifest records its step" ||
    { echo "$1.inputs.toml has no preparation_step = $2"; return 1; }
}
# step_not_recorded PREFIX: a stage at the default 0.15 has the manifest states always had
step_not_recorded() {
  ! grep -q 'preparation_step' "$1.inputs.toml" && echo "ok: at 0.15 $(basename "$1")'s manifest is as before" ||
    { echo "$1.inputs.toml records a preparation_step at the default"; return 1; }
}
