#!/usr/bin/env bash
# Where the real-data tests' files come from, where they go, and whether they are there.
#
# The real-data tests (every test named real_data_*) read public files that the repository may not
# carry. They are ignored by a plain `cargo test --workspace` (its summary counts them as ignored,
# each with its reason) and run with
#     cargo test --workspace -- --ignored real_data
# CI runs them all and fails if a file is missing. They look for the files in the folder
# `shared/real-data/` beside the repository's folder (../shared/real-data from the repository root);
# TUMBLE_REAL_DATA=DIR points them elsewhere.
#
# Usage: scripts/public_data.sh          (lists the files, their sources, and which are present)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dir="${TUMBLE_REAL_DATA:-$root/../shared/real-data}"

missing=0
file() { # path-under-dir, then the lines saying where it comes from
  local rel="$1"
  shift
  if [[ -f "$dir/$rel" ]]; then
    printf 'present  %s\n' "$rel"
  else
    printf 'MISSING  %s\n' "$rel"
    missing=$((missing + 1))
  fi
  for line in "$@"; do printf '         %s\n' "$line"; done
}

echo "real-data folder: $dir"
file alcdef/ALCDEF_999_Zachia_20170614_142554.txt \
  "(999) Zachia, B. D. Warner's ALCDEF submission (4 blocks, 1999 Sep 4-8), exported 2017-06-14." \
  "Source: the ALCDEF database (https://alcdef.org, object 999), or the GitHub repository" \
  "dnl-blkv/alcdef-php, test/ALCDEF_999_Zachia_20170614_142554.txt. Keep the CRLF line ends."
file alcdef/ALCDEF_1_Ceres.TXT \
  "(1) Ceres, R. D. Stephens (5 blocks, 2011 Sep 13 - Oct 2, 1210 points)." \
  "Source: the ALCDEF database (https://alcdef.org, object 1), or the GitHub repository" \
  "r-zachary-murray/ALCDEF-file-reader, ALCDEF_1_Ceres.TXT."
file oumuamua/fraser2018/fraser2018_suppl_table1.csv \
  "1I/'Oumuamua photometry, Fraser et al. (2018), Nature Astronomy 2, 383, Supplementary Table 1" \
  "(doi:10.1038/s41550-018-0398-z), 339 rows, as CSV with the header" \
  "mjd_utc,mag,mag_err_plus,mag_err_minus,filter,H_r,H_r_err_plus,H_r_err_minus,source" \
  "(transcribe the table of the Supplementary Information PDF; the tests use mjd_utc and H_r)."
for body in asteroid earth sun; do
  file "oumuamua/horizons_vectors/$body.eph" \
    "JPL Horizons VECTORS table (https://ssd.jpl.nasa.gov/horizons/): target $( \
      case $body in asteroid) echo "A/2017 U1 ('Oumuamua)";; earth) echo "399 (Earth)";; sun) echo "10 (Sun)";; esac)," \
    "centre @0 (Solar System Barycentre), ecliptic and mean equinox of J2000, TDB, positions only," \
    "epochs JD 2458051.5, 2458054.1667, 2458056.8333 (the table between \$\$SOE and \$\$EOE)."
done

if ((missing > 0)); then
  echo
  echo "$missing file(s) missing: the real-data tests that need them fail when asked to run."
  exit 1
fi
echo
echo "all present: cargo test --workspace -- --ignored real_data runs the real-data set."
