#!/bin/sh
# unit_checks.sh APP WORKDIR: the CLI's unit-mistake checks, end to end.
# Each likely mistake (microstrain, percent, microseconds, millimetres in an
# m key, GPa in a Pa key, degrees Celsius, Pa in an MPa column) must exit 2
# with a message naming it and write nothing; a legitimate extreme input of
# each kind must be accepted; --skip-unit-checks must let the mistake through.
# Also: a record of the wrong sign or with no pulse is refused, and an
# unwritable --summary leaves no --out file behind.
app=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
fail() { echo "unit_checks: FAIL: $*"; fails=$((fails + 1)); }

# expectRefusal NAME REGEX OUTPUT ARGS...: exit 2, message, OUTPUT not written.
expectRefusal() {
    name=$1 regex=$2 output=$3; shift 3
    rm -f "$output"
    out=$("$app" "$@" 2>&1); rc=$?
    if [ "$rc" -ne 2 ]; then fail "$name: exit code $rc, expected 2: $out"; return; fi
    if ! printf '%s' "$out" | grep -q -E -- "$regex"; then fail "$name: message does not match '$regex': $out"; return; fi
    if [ -e "$output" ]; then fail "$name: $output was written"; return; fi
    if ls ./*.partial >/dev/null 2>&1; then fail "$name: a staging file was left behind"; return; fi
    echo "unit_checks: ok: $name"
}
# expectAccepted NAME OUTPUT ARGS...
expectAccepted() {
    name=$1 output=$2; shift 2
    rm -f "$output"
    out=$("$app" "$@" 2>&1); rc=$?
    if [ "$rc" -ne 0 ]; then fail "$name: exit code $rc: $out"; return; fi
    [ -s "$output" ] || fail "$name: $output not written"
    echo "unit_checks: ok: $name (accepted)"
}

cat > rig.json <<'JSON'
{
  "bar": {"modulus_Pa": 194e9, "density_kg_per_m3": 7760, "diameter_m": 0.025, "wave_speed_m_per_s": 5020,
          "input_length_m": 4.0, "output_length_m": 4.0},
  "striker": {"outer_diameter_m": 0.0427, "wall_m": 0.0035, "length_m": 2.0},
  "specimen": {"gauge_length_m": 0.020, "width_m": 0.007, "thickness_m": 0.0012},
  "gauges": [{"name": "gauge_0", "bar": "input", "distance_m": 1.5},
             {"name": "gauge_1", "bar": "input", "distance_m": 0.5},
             {"name": "gauge_2", "bar": "output", "distance_m": 0.5}]
}
JSON
sed 's/"gauge_length_m": 0.020/"gauge_length_m": 20/' rig.json > rig_mm.json
sed 's/"gauge_length_m": 0.020/"gauge_length_m": 0.1/' rig.json > rig_long.json
sed 's/"modulus_Pa": 194e9/"modulus_Pa": 194/' rig.json > rig_gpa.json
cat > law.json <<'JSON'
{"A_MPa": 609, "B_MPa": 1008.5, "n": 0.5787, "C": 0.012822, "m": 3.9,
 "reference_strain_rate_per_s": 2.8e-4, "reference_temperature_K": 293, "melting_temperature_K": 1700,
 "elastic_modulus_MPa": 200000, "density_kg_per_m3": 7800}
JSON
"$app" synth shtb --law law.json --rig rig.json --temperature 293 --out record.csv --seed 3 > /dev/null || { echo "unit_checks: synth failed"; exit 1; }
# Scaled copies: columns 2-4 (strains) or column 1 (time); comment lines kept.
scale() { awk -F, -v OFS=, -v f="$2" -v cols="$3" '/^#/ || /^time_s/ {print; next} {for (i = 1; i <= NF; i++) if (index(cols, i)) $i = $i * f; print}' record.csv > "$1"; }
scale record_microstrain.csv 1e6 234
scale record_percent.csv 100 234
scale record_marage.csv 8 234
scale record_us.csv 1e6 1
scale record_negated.csv -1 234
scale record_zero.csv 0 234
scale record_output_inverted.csv -1 4

expectRefusal shtb_microstrain "column gauge_0: a bar strain of .*looks like microstrain" s.csv \
    shtb --rig rig.json --record record_microstrain.csv --out s.csv
expectRefusal shtb_percent "looks like percent" s.csv shtb --rig rig.json --record record_percent.csv --out s.csv
expectRefusal shtb_microseconds "column time_s: a sampling step of 1 s .*looks like microseconds" s.csv \
    shtb --rig rig.json --record record_us.csv --out s.csv
expectRefusal shtb_millimetres "rig_mm.json, key 'specimen.gauge_length_m': '20' .*looks like millimetres \\(0.02 m\\?\\)" s.csv \
    shtb --rig rig_mm.json --record record.csv --out s.csv
expectRefusal shtb_gigapascal "key 'bar.modulus_Pa': '194' .*looks like GPa" s.csv shtb --rig rig_gpa.json --record record.csv --out s.csv
expectRefusal shtb_compression_positive "a compressive first pulse .*--compression-positive" s.csv \
    shtb --rig rig.json --record record_negated.csv --out s.csv
expectRefusal shtb_one_channel_inverted "column gauge_2: a compressive first pulse" s.csv \
    shtb --rig rig.json --record record_output_inverted.csv --out s.csv
expectRefusal shtb_no_pulse "column gauge_0: a constant record" s.csv shtb --rig rig.json --record record_zero.csv --out s.csv
expectRefusal shtb_unwritable_summary "cannot open the file for writing \\(--summary\\)" s.csv \
    shtb --rig rig.json --record record.csv --out s.csv --summary no_such_dir/s.json
expectAccepted shtb_compression_positive_flag s.csv shtb --rig rig.json --record record_negated.csv --out s.csv --compression-positive
expectAccepted shtb_percent_skip s.csv shtb --rig rig.json --record record_percent.csv --out s.csv --skip-unit-checks
expectAccepted shtb_strong_bar s.csv shtb --rig rig.json --record record_marage.csv --out s.csv
expectAccepted shtb_long_specimen s.csv shtb --rig rig_long.json --record record.csv --out s.csv
expectAccepted shtb_millimetres_skip s.csv shtb --rig rig_mm.json --record record.csv --out s.csv --skip-unit-checks

# jc-fit: temperatures, stresses and strains.
awk 'BEGIN {print "plastic_strain,true_stress_MPa"; for (i = 1; i <= 20; i++) {e = 0.01 * i; printf "%g,%g\n", e, 600 + 900 * e ^ 0.5}}' > c1.csv
awk 'BEGIN {print "plastic_strain,true_stress_MPa"; for (i = 1; i <= 20; i++) {e = 0.01 * i; printf "%g,%g\n", e, 1.05 * (600 + 900 * e ^ 0.5)}}' > c2.csv
awk -F, -v OFS=, 'NR == 1 {print; next} {print $1, $2 * 1e6}' c1.csv > c1_pa.csv
awk -F, -v OFS=, 'NR == 1 {print; next} {print $1 * 100, $2}' c1.csv > c1_percent.csv
awk -F, -v OFS=, 'NR == 1 {print; next} {print $1 * 10, $2 * 6}' c1.csv > c1_extreme.csv
printf 'file,strain_rate,temperature\nc1.csv,1,20\nc2.csv,350,20\n' > m_celsius.csv
printf 'file,strain_rate,temperature\nc1.csv,1,293\nc2.csv,350,293\nc1.csv,1,293\n' > m_duplicate.csv
printf 'file,strain_rate,temperature\nc1_pa.csv,1,293\nc2.csv,350,293\n' > m_pa.csv
printf 'file,strain_rate,temperature\nc1_percent.csv,1,293\nc2.csv,350,293\n' > m_percent.csv
printf 'file,strain_rate,temperature\nc1.csv,1,77\nc2.csv,350,293\n' > m_nitrogen.csv
printf 'file,strain_rate,temperature\nc1_extreme.csv,1,293\nc2.csv,350,293\n' > m_extreme.csv
jc="jc-fit --reference-rate 1 --reference-temperature 293 --melting-temperature 1700 --out fit.json"
expectRefusal jc_celsius "m_celsius.csv line 2, column temperature: '20' .*looks like degrees Celsius \\(293.15 K\\?\\)" fit.json $jc --curves m_celsius.csv
expectRefusal jc_duplicate "m_duplicate.csv line 4, column file: 'c1.csv' .*each curve once \\(it is also on line 2\\)" fit.json $jc --curves m_duplicate.csv
expectRefusal jc_pascal "c1_pa.csv, column true_stress_MPa: .*looks like Pa" fit.json $jc --curves m_pa.csv
expectRefusal jc_percent "c1_percent.csv, column plastic_strain: '20' .*looks like percent" fit.json $jc --curves m_percent.csv
expectAccepted jc_liquid_nitrogen fit.json $jc --curves m_nitrogen.csv
expectAccepted jc_large_strain_high_stress fit.json $jc --curves m_extreme.csv
expectAccepted jc_celsius_skip fit.json $jc --curves m_celsius.csv --skip-unit-checks

# A fit that ends on a bound is written, flagged and exits 4: A = 0 in the data.
awk 'BEGIN {print "plastic_strain,true_stress_MPa"; for (i = 1; i <= 20; i++) {e = 0.01 * i; printf "%g,%g\n", e, 900 * e ^ 0.5}}' > b1.csv
awk 'BEGIN {print "plastic_strain,true_stress_MPa"; for (i = 1; i <= 20; i++) {e = 0.01 * i; printf "%g,%g\n", e, 1.05 * 900 * e ^ 0.5}}' > b2.csv
printf 'file,strain_rate,temperature\nb1.csv,1,293\nb2.csv,350,293\n' > m_bound.csv
rm -f fit.json
out=$("$app" $jc --curves m_bound.csv 2>&1); rc=$?
if [ "$rc" -ne 4 ]; then fail "jc_bound: exit code $rc, expected 4: $out"
elif ! printf '%s' "$out" | grep -q "A = .* ends on its bound"; then fail "jc_bound: no bound warning: $out"
elif ! grep -q '"at_bound": true' fit.json; then fail "jc_bound: fit.json does not mark the bound"
else echo "unit_checks: ok: jc_bound (exit 4, flagged)"; fi

# Replicated conditions: the intervals come from the cluster bootstrap.
awk -F, -v OFS=, 'NR == 1 {print; next} {print $1, $2 * 1.01}' c1.csv > c1r.csv
awk -F, -v OFS=, 'NR == 1 {print; next} {print $1, $2 * 0.99}' c2.csv > c2r.csv
printf 'file,strain_rate,temperature\nc1.csv,1,293\nc1r.csv,1,293\nc2.csv,350,293\nc2r.csv,350,293\n' > m_replicates.csv
expectAccepted jc_bootstrap fit.json $jc --curves m_replicates.csv --bootstrap 50
grep -q '"interval_method": "cluster bootstrap' fit.json || fail "jc_bootstrap: intervals not from the bootstrap"
grep -q '"ci95_residuals_only"' fit.json || fail "jc_bootstrap: residual-only intervals not kept beside"

# The modified model's coefficients get bootstrap intervals too.
for f in c1 c1r c2 c2r; do awk -F, -v OFS=, 'NR == 1 {print; next} {print $1, $2 * 0.93}' $f.csv > ${f}_hot.csv; done
printf 'file,strain_rate,temperature\nc1.csv,1,293\nc1r.csv,1,293\nc2.csv,350,293\nc2r.csv,350,293\nc1_hot.csv,1,400\nc1r_hot.csv,1,400\nc2_hot.csv,350,400\nc2r_hot.csv,350,400\n' > m_modified.csv
expectAccepted jc_modified_bootstrap fit.json $jc --curves m_modified.csv --model modified --bootstrap 30
grep -q '"coefficient_intervals_method": "cluster bootstrap' fit.json || fail "jc_modified_bootstrap: no coefficient intervals"

# Taylor-Quinney heating: needs density and heat capacity; the fast curve heats.
expectRefusal jc_taylor_quinney_needs_density "--density.*needed by --taylor-quinney" fit.json $jc --curves m_replicates.csv \
    --taylor-quinney 0.9
expectAccepted jc_taylor_quinney fit.json $jc --curves m_replicates.csv --bootstrap 0 --taylor-quinney 0.9 --density 7800 --specific-heat 477
grep -q '"temperature_rise_K"' fit.json || fail "jc_taylor_quinney: no temperature rise reported"

# Material cards: the fitted numbers in LS-DYNA's fixed 10-character fields
# and Abaqus' keywords; refused for the modified model.
expectAccepted jc_cards jc.k $jc --curves m_replicates.csv --bootstrap 0 --lsdyna-card jc.k --abaqus-card jc.inp \
    --density 7800 --elastic-modulus 200000
A=$(sed -n 's/.*"A": \([0-9.e+-]*\),*$/\1/p' fit.json | head -1)
awk -v A="$A" 'prev ~ /^\$ +a +b/ {a = substr($0, 1, 10) + 0; if (a == 0 || (a - A) / A > 1e-4 || (A - a) / A > 1e-4) {print "A on the card " a " against the fit " A; bad = 1}; seen = 1}
    {prev = $0} END {exit (bad || !seen)}' jc.k || fail "jc_cards: LS-DYNA card's A does not match the fit ($A)"
grep -q '^\*PLASTIC, HARDENING=JOHNSON COOK' jc.inp || fail "jc_cards: no Abaqus Johnson-Cook plasticity"
grep -q 'm not identified from the data, held at 1' jc.k || fail "jc_cards: the held m is not said"
# Fracture constants into the cards: tension only gives D1 = the bracket, D2 = D3 = 0.
awk 'BEGIN {print "triaxiality,strain_rate,temperature,failure_strain"; print "0.3333,1,293,0.8"; print "0.3333,1,293,0.82"; print "0.3333,100,293,0.85"; print "0.3333,100,293,0.86"}' > fail.csv
"$app" jc-fracture --failures fail.csv --reference-rate 1 --reference-temperature 293 --melting-temperature 1700 --out fr.json > /dev/null || fail "jc-fracture"
expectAccepted jc_cards_fracture jc.k $jc --curves m_replicates.csv --bootstrap 0 --lsdyna-card jc.k --abaqus-card jc.inp \
    --density 7800 --elastic-modulus 200000 --fracture fr.json
grep -q 'D1 = the bracket 0.8' jc.k || fail "jc_cards_fracture: the bracket is not D1: $(head -1 jc.k)"
grep -q '^\*DAMAGE INITIATION, CRITERION=JOHNSON COOK' jc.inp || fail "jc_cards_fracture: no Abaqus damage initiation"

expectRefusal jc_cards_modified "--lsdyna-card.*--model original" jc2.k $jc --curves m_replicates.csv --model modified \
    --lsdyna-card jc2.k --density 7800 --elastic-modulus 200000

[ "$fails" -eq 0 ] || { echo "unit_checks: $fails failure(s)"; exit 1; }
echo "unit_checks: all passed"
