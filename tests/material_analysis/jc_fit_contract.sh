#!/bin/sh
# jc_fit_contract.sh CLI WORKDIR
# The exact jc-fit contract on synthetic curves whose answer is known:
# 4340 steel, Johnson & Cook (1983): A=792 MPa, B=510 MPa, n=0.26, C=0.014,
# m=1.03, Tm=1793 K; reference 294 K, 1 1/s. Curves: synth quasi-static
# (isothermal, 2000 points, 1 % stress noise, seeds 1..12) at 1, 100, 3000 1/s
# x 294, 500, 700, 900 K, reduced by `tensile`. Tolerances are the required ones:
# A, B 3 %; n 5 %; C, m 10 %. Checks the JSON shape of both models too.
cli=$1
work=$2
rm -rf "$work" && mkdir -p "$work/curves" || exit 1
cat > "$work/law.json" <<LAW
{"model": "johnson-cook", "A_MPa": 792, "B_MPa": 510, "n": 0.26, "C": 0.014, "m": 1.03,
 "reference_strain_rate_per_s": 1, "reference_temperature_K": 294, "melting_temperature_K": 1793,
 "elastic_modulus_MPa": 205000}
LAW
echo "file,strain_rate,temperature" > "$work/curves/manifest.csv"
echo "file,strain_rate,temperature" > "$work/curves/manifest-total.csv"
seed=0
for T in 294 500 700 900; do
    for rate in 1 100 3000; do
        seed=$((seed + 1))
        "$cli" synth quasi-static --law "$work/law.json" --strain-rate $rate --temperature $T --seed $seed \
            --out "$work/eng-$T-$rate.csv" > /dev/null || exit 1
        "$cli" tensile --curve "$work/eng-$T-$rate.csv" --modulus 205000 --out "$work/p-$T-$rate.json" \
            --plastic-out "$work/curves/c-$T-$rate.csv" --true-out "$work/curves/t-$T-$rate.csv" || exit 1
        echo "c-$T-$rate.csv,$rate,$T" >> "$work/curves/manifest.csv"
        echo "t-$T-$rate.csv,$rate,$T" >> "$work/curves/manifest-total.csv"
    done
done
"$cli" jc-fit --curves "$work/curves/manifest.csv" --reference-rate 1 --reference-temperature 294 \
    --melting-temperature 1793 --model original --out "$work/fit.json" || exit 1
"$cli" jc-fit --curves "$work/curves/manifest.csv" --reference-rate 1 --reference-temperature 294 \
    --melting-temperature 1793 --model modified --out "$work/fit-modified.json" || exit 1
# Curves as total true strain (true_strain,true_stress_MPa), converted by jc-fit.
"$cli" jc-fit --curves "$work/curves/manifest-total.csv" --reference-rate 1 --reference-temperature 294 \
    --melting-temperature 1793 --model original --strain-measure total --modulus 205000 \
    --out "$work/fit-total.json" || exit 1
top() { sed -n "s/^  \"$2\": \([^,]*\),\{0,1\}\$/\1/p" "$1" | head -n 1; }
status=0
check() { # name reference tolerance
    got=$(top "$work/fit.json" "$1")
    if awk -v g="$got" -v w="$2" -v t="$3" -v p="$1" 'BEGIN { if (g == "" || g == "null") exit 1; e = (g - w) / w; if (e < 0) e = -e; printf "%s = %g (reference %g, error %.2f %%, tolerance %g %%)\n", p, g, w, 100 * e, 100 * t; exit !(e <= t) }'; then :; else
        echo "FAIL: $1 = '$got' not within $3 of $2"; status=1
    fi
}
check A 792 0.03; check B 510 0.03; check n 0.26 0.05; check C 0.014 0.10; check m 1.03 0.10
for k in A B; do
    a=$(top "$work/fit.json" $k); b=$(top "$work/fit-total.json" $k)
    awk -v a="$a" -v b="$b" -v k=$k 'BEGIN { d = (a - b) / a; if (d < 0) d = -d; printf "%s from total strain %g vs plastic %g\n", k, b, a; exit !(d < 1e-6) }' ||
        { echo "FAIL: --strain-measure total gives a different $k"; status=1; }
done
curves=$(grep -c '"relative_error"' "$work/fit.json")
[ "$curves" -eq 12 ] || { echo "FAIL: $curves curves with relative_error, expected 12"; status=1; }
grep -q '"file": "c-900-3000.csv"' "$work/fit.json" || { echo "FAIL: curve file names missing"; status=1; }
for k in A0 A1 A2 A3 B0 B1 B2 B3 n0 n1 n2 n3 C m; do
    v=$(top "$work/fit-modified.json" $k)
    case "$v" in ''|null) echo "FAIL: modified fit lacks a number for $k"; status=1 ;; esac
done
[ $status -eq 0 ] && echo "jc_fit_contract: ok"
exit $status
