#!/bin/sh
# asan_good_paths.sh CLI INPUTS WORKDIR
# Runs every subcommand on valid inputs with the sanitized CLI; any sanitizer
# report (or a non-zero exit) fails. Inputs: the SUS821L1 tutorial's law and rig.
cli=$1
inputs=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
run() {
    out=$("$cli" "$@" 2>&1); rc=$?
    if [ $rc -ne 0 ] || printf '%s' "$out" | grep -q -E "AddressSanitizer|LeakSanitizer|runtime error:"; then
        printf '%s\n' "$out"; echo "asan_good_paths: FAIL (exit $rc): $*"; exit 1
    fi
}
run synth quasi-static --law "$inputs/law.json" --strain-rate 2.8e-4 --temperature 293 --points 500 --out qs.csv
run tensile --curve qs.csv --modulus 200000 --out qs.json --true-out qs-true.csv --plastic-out qs-plastic.csv
run synth shtb --law "$inputs/law.json" --rig "$inputs/rig.json" --temperature 293 --impact-speed 8.2 --voltages --out rec.csv --truth truth.csv
run shtb --record rec.csv --rig "$inputs/rig.json" --signal voltage --dispersion-correction --convention study --out curve.csv --summary summary.json
run shtb --record rec.csv --rig "$inputs/rig.json" --signal voltage --alignment bar-only --out curve-bar.csv --plot-waves waves.png
run tensile --curve curve.csv --stress-column stress_back_face_MPa --modulus 200000 --min-strain 0.002 --up-to-max-strain --true-out shtb-true.csv --plastic-out shtb-plastic.csv --out shtb.json
rate=$(sed -n 's/^  "mean_plastic_strain_rate_per_s": \([0-9.eE+-]*\),\{0,1\}$/\1/p' summary.json)
printf 'file,strain_rate,temperature\nqs-plastic.csv,2.8e-4,293\nshtb-plastic.csv,%s,293\n' "$rate" > manifest.csv
printf 'file,strain_rate,temperature\nqs-true.csv,2.8e-4,293\nshtb-true.csv,%s,293\n' "$rate" > manifest-true.csv
run jc-fit --curves manifest.csv --reference-rate 2.8e-4 --reference-temperature 293 --melting-temperature 1700 --model original --out fit.json \
    --lsdyna-card jc.k --abaqus-card jc.inp --density 7800 --elastic-modulus 200000 --specific-heat 500
# Replicates (the same curves twice): the bootstrap path.
printf 'file,strain_rate,temperature\nqs-plastic.csv,2.8e-4,293\nqs-plastic.csv,2.8e-4,293\nshtb-plastic.csv,%s,293\n' "$rate" > manifest-replicates.csv
cp qs-plastic.csv qs-plastic-2.csv
sed -i '3s/qs-plastic.csv/qs-plastic-2.csv/' manifest-replicates.csv
run jc-fit --curves manifest-replicates.csv --reference-rate 2.8e-4 --reference-temperature 293 --melting-temperature 1700 --bootstrap 20 --out fit-bootstrap.json
printf 'triaxiality,strain_rate,temperature,failure_strain\n0.3333,1,293,0.8\n0.3333,100,293,0.82\n0.3333,1,500,0.9\n0.3333,100,500,0.93\n0.6,1,293,0.5\n1.0,1,293,0.3\n' > failures.csv
run jc-fracture --failures failures.csv --reference-rate 1 --reference-temperature 293 --melting-temperature 1700 --out fracture.json
run sensitivity --curves manifest-true.csv --out sensitivity.json
run synth dimples --out dimples.pgm --seed 2
run dimples --image dimples.pgm --scale 0.05 --out dimples.csv --summary dimples.json
echo "asan_good_paths: ok"
