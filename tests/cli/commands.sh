#!/usr/bin/env bash
# --version, help and help keys answer and exit 0.
set -eu
laden=$1
"$laden" --version | grep -q "^laden [0-9]"
"$laden" help | grep -q "run"
"$laden" help keys | grep -q "fluid.density"
"$laden" help | grep -q "check"
echo "ok"
