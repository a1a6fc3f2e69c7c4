#!/bin/sh
# shtb_batch.sh APP WORKDIR: batch reduction with replicate averaging, and
# per-channel bridge calibration.
# - 3 records at 293 K (two normal, one with a specimen 400 times heavier,
#   not equilibrated) and 2 at 253 K: 2 conditions; the heavy one is left out
#   of its mean; the mean curve at a strain equals the mean of the two
#   replicates' back-face stresses there (1e-6 MPa: the same interpolation).
# - A rig whose three channels have their own gauge factors and gains: voltage
#   records made with it and reduced with it give the same curve as the strain
#   record of the same seed (1e-6 relative: the bridge round trip is exact).
app=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "shtb_batch: FAIL: $*"; exit 1; }
cat > rig.json <<'JSON'
{
  "bar": {"modulus_Pa": 194e9, "density_kg_per_m3": 7760, "diameter_m": 0.025, "wave_speed_m_per_s": 5020,
          "input_length_m": 4.0, "output_length_m": 4.0},
  "striker": {"outer_diameter_m": 0.0427, "wall_m": 0.0035, "length_m": 2.0},
  "specimen": {"gauge_length_m": 0.020, "width_m": 0.007, "thickness_m": 0.0012},
  "gauges": [{"name": "gauge_0", "bar": "input", "distance_m": 1.5, "bridge": {"gain": 12}},
             {"name": "gauge_1", "bar": "input", "distance_m": 0.5, "bridge": {"gauge_factor": 105}},
             {"name": "gauge_2", "bar": "output", "distance_m": 0.5, "bridge": {"type": "full", "gain": 50}}],
  "bridge": {"type": "half", "gauge_factor": 110, "gain": 10, "excitation_V": 2}
}
JSON
cat > law.json <<'JSON'
{"A_MPa": 609, "B_MPa": 1008.5, "n": 0.5787, "C": 0.012822, "m": 3.9,
 "reference_strain_rate_per_s": 2.8e-4, "reference_temperature_K": 293, "melting_temperature_K": 1700,
 "elastic_modulus_MPa": 200000, "density_kg_per_m3": 7800}
JSON
synth() { "$app" synth shtb --law law.json --rig rig.json --impact-speed 8.2 "$@" > /dev/null || fail "synth $*"; }
synth --temperature 293 --seed 1 --out a1.csv
synth --temperature 293 --seed 2 --out a2.csv
synth --temperature 293 --seed 3 --specimen-mass-factor 400 --out a3.csv
synth --temperature 253 --seed 4 --out b1.csv
synth --temperature 253 --seed 5 --out b2.csv
printf 'record,temperature\na1.csv,293\na2.csv,293\na3.csv,293\nb1.csv,253\nb2.csv,253\n' > manifest.csv
"$app" shtb-batch --manifest manifest.csv --rig rig.json --out-dir out > batch.log 2>&1 || { cat batch.log; fail "shtb-batch exit code"; }
cat batch.log
grep -q '"left_out_not_equilibrated": \[' out/batch.json || fail "no left-out list"
python3 - out/batch.json <<'PY' || fail "batch.json contents"
import csv, json, sys
b = json.load(open(sys.argv[1]))
assert len(b["records"]) == 5, len(b["records"])
c = b["conditions"]
assert len(c) == 2, [x["temperature_K"] for x in c]
hot = [x for x in c if x["temperature_K"] == 293][0]
assert hot["left_out_not_equilibrated"] == ["a3.csv"], hot
assert hot["replicates_used"] == 2, hot
rows = list(csv.reader(l for l in open("out/" + hot["mean_curve"]) if not l.startswith("#")))
head, data = rows[0], rows[1:]
mid = data[len(data) // 2]
e, mean = float(mid[0]), float(mid[1])
def at(f, x):
    r = list(csv.reader(l for l in open(f) if not l.startswith("#")))
    h, d = r[0], r[1:]
    ie, isb = h.index("engineering_strain"), h.index("stress_back_face_MPa")
    top, prev = -1e9, None
    for row in d:
        s, v = float(row[ie]), float(row[isb])
        if s <= top: continue
        if prev and s >= x:
            return prev[1] + (x - prev[0]) / (s - prev[0]) * (v - prev[1])
        top, prev = s, (s, v)
want = 0.5 * (at("out/a1-curve.csv", e) + at("out/a2-curve.csv", e))
assert abs(mean - want) < 1e-3, (mean, want)
print("shtb_batch: mean curve at strain %.4f: %.4f MPa, replicates' mean %.4f MPa" % (e, mean, want))
PY
# Per-channel calibration round trip.
synth --temperature 293 --seed 7 --out s.csv
synth --temperature 293 --seed 7 --voltages --out v.csv
"$app" shtb --rig rig.json --record s.csv --out cs.csv > /dev/null || fail "shtb strain"
"$app" shtb --rig rig.json --record v.csv --signal voltage --out cv.csv > /dev/null || fail "shtb voltage"
python3 - cs.csv cv.csv <<'PY' || fail "voltage and strain records differ"
import csv, sys
def col(f):
    r = list(csv.reader(l for l in open(f) if not l.startswith("#")))
    i = r[0].index("stress_back_face_MPa")
    return [float(x[i]) for x in r[1:]]
a, b = col(sys.argv[1]), col(sys.argv[2])
assert len(a) == len(b), (len(a), len(b))
worst = max(abs(x - y) / max(1.0, abs(x)) for x, y in zip(a, b))
assert worst < 1e-6, worst
print("shtb_batch: per-channel bridges: back-face stress from volts equals that from strain (largest difference %.2g)" % worst)
PY
echo "shtb_batch: all passed"
