#!/usr/bin/env bash
# `laden paper` mechanics on a two-run campaign of a tiny Poiseuille case:
# a bad key in any run fails before anything runs (exit 2); a run whose
# `requires` key is undeclared is skipped as "not run"; a completed run with the
# same resolved parameters is reused, --force reruns it; per-run CPU times go to
# runs/timings.csv; the report script gets --quick. Then tools/paper_check.py
# passes and fails on a hand-made summary.csv.
set -eu
laden=$1
src=$2
python=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive

cat > "$work/report.py" <<'EOF'
import pathlib, sys
pathlib.Path(sys.argv[1], "index.html").write_text("report " + " ".join(sys.argv[2:]))
EOF
write_campaign() {  # $1: overrides of the second run
  cat > "$work/campaign.toml" <<EOF
report.script = "report.py"
[[run]]
name = "short"
case = "$src/cases/paper/poiseuille.toml"
set = ["case.end_time=0.0004", "sph.analysis.times=[0.0004]"]
quick = ["case.end_time=0.0002", "sph.analysis.times=[0.0002]"]
[[run]]
name = "second"
case = "$src/cases/paper/poiseuille.toml"
set = [$1]
[[run]]
name = "optional"
case = "$src/cases/paper/poiseuille.toml"
requires = ["no_such_section.no_such_key"]
EOF
}

# A typo in the second run: nothing runs.
write_campaign '"case.end_time=0.0002", "sph.analysis.times=[0.0002]", "sph.no_such_key=1"'
set +e
"$laden" paper --campaign "$work/campaign.toml" --out "$work/report" --quick > "$work/log" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "a bad key gave exit $rc, expected 2"; cat "$work/log"; exit 1; }
grep -q "sph.no_such_key" "$work/log" || { echo "the error does not name the key"; cat "$work/log"; exit 1; }
[ ! -e "$work/report/runs/short" ] || { echo "a run started before every case was validated"; exit 1; }

# Valid: both run, the optional one is skipped.
write_campaign '"case.end_time=0.0002", "sph.analysis.times=[0.0002]"'
"$laden" paper --campaign "$work/campaign.toml" --out "$work/report" --quick > "$work/log" 2>&1 ||
  { echo "the campaign failed"; cat "$work/log"; exit 1; }
grep -q "not run: optional" "$work/log" || { echo "the optional run was not reported as not run"; cat "$work/log"; exit 1; }
grep -q "short.*done" "$work/log" || { echo "the run did not run"; cat "$work/log"; exit 1; }
grep -q "end_time = 0.0002" "$work/report/runs/short/case.resolved.toml" || { echo "--quick overrides not applied"; exit 1; }
grep -q "^short,done," "$work/report/runs/timings.csv" || { echo "no timing row"; cat "$work/report/runs/timings.csv"; exit 1; }
grep -q "^optional,not run" "$work/report/runs/timings.csv" || { echo "no not-run row"; exit 1; }
grep -q "cpu_seconds" "$work/report/runs/short.timing.json"
grep -q "report --quick" "$work/report/index.html" || { echo "report script not called with --quick"; exit 1; }

# Same parameters: reused; --force: run again; other parameters: run again.
"$laden" paper --campaign "$work/campaign.toml" --out "$work/report" --quick > "$work/log" 2>&1
grep -q "short.*reused" "$work/log" || { echo "a matching run was not reused"; cat "$work/log"; exit 1; }
"$laden" paper --campaign "$work/campaign.toml" --out "$work/report" --quick --force --only short > "$work/log" 2>&1
grep -q "short.*done" "$work/log" || { echo "--force did not rerun"; cat "$work/log"; exit 1; }
"$laden" paper --campaign "$work/campaign.toml" --out "$work/report" --only short > "$work/log" 2>&1
grep -q "short.*done" "$work/log" || { echo "other parameters reused an old run"; cat "$work/log"; exit 1; }

# A run that fails: the campaign goes on and exits 3.
write_campaign '"case.end_time=0.0001", "sph.analysis.times=[0.0002]"'
set +e
"$laden" paper --campaign "$work/campaign.toml" --out "$work/report" --quick > "$work/log" 2>&1
rc=$?
set -e
[ "$rc" -eq 3 ] || { echo "a failing run gave exit $rc, expected 3"; cat "$work/log"; exit 1; }
grep -q "second.*FAILED" "$work/log" || { echo "the failure is not reported"; cat "$work/log"; exit 1; }

# The checker: within tolerance passes, outside fails, a missing number fails.
mkdir -p "$work/fake"
cat > "$work/fake/summary.csv" <<'EOF'
id,quantity,paper,laden_sph,laden_fvm,analytic,difference
a,velocity,0.9,0.99,not run,1.0,
EOF
cat > "$work/checks.toml" <<'EOF'
[[check]]
row = "a"
column = "laden_sph"
reference = "analytic"
tolerance = 0.02
reason = "test"
EOF
"$python" "$src/tools/paper_check.py" "$work/fake" "$work/checks.toml" > "$work/log" || { cat "$work/log"; exit 1; }
sed -i 's/tolerance = 0.02/tolerance = 0.005/' "$work/checks.toml"
if "$python" "$src/tools/paper_check.py" "$work/fake" "$work/checks.toml" > "$work/log"; then
  echo "a 1% deviation passed a 0.5% tolerance"; exit 1
fi
grep -q "FAIL" "$work/log"
sed -i 's/laden_sph/laden_fvm/; s/tolerance = 0.005/tolerance = 0.5/' "$work/checks.toml"
if "$python" "$src/tools/paper_check.py" "$work/fake" "$work/checks.toml" > "$work/log"; then
  echo "a missing number passed"; exit 1
fi
echo "ok"
