#!/usr/bin/env python3
"""The wording rules of the paper report's discussion (tools/paper_verdict.py,
tools/paper_discussion.py): every verdict follows from a stated tolerance and
names the run it speaks of. A table of cases, each with the phrase worked out
by hand; run as `paper_wording.py SOURCE_DIR` (ctest: source.paper_wording)."""
import pathlib
import re
import sys
import tempfile
import unittest

SOURCE = pathlib.Path(sys.argv.pop(1) if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2])
sys.path.insert(0, str(SOURCE / "tools"))

import paper_discussion  # noqa: E402
from paper_runs import Runs  # noqa: E402
from paper_table import rows  # noqa: E402
from paper_verdict import relative, target, verdict  # noqa: E402

REF = "the analytic value"

# (relative difference, tolerance, expected phrase); the percentages are 100 * rel by hand.
VERDICTS = [
    (0.0, 0.02, "agrees with the analytic value within 2% (+0.0%)"),
    (0.004, 0.02, "agrees with the analytic value within 2% (+0.4%)"),
    (-0.013, 0.02, "agrees with the analytic value within 2% (-1.3%)"),
    (0.02, 0.02, "agrees with the analytic value within 2% (+2.0%)"),  # on the tolerance: agrees
    (-0.0199, 0.02, "agrees with the analytic value within 2% (-2.0%)"),
    (0.021, 0.02, "is 2.1% above the analytic value (outside the 2% tolerance)"),
    # 2.04% would print as 2.0% with one digit, the tolerance itself: two digits then
    (0.0204, 0.02, "is 2.04% above the analytic value (outside the 2% tolerance)"),
    (-0.046, 0.02, "is 4.6% below the analytic value (outside the 2% tolerance)"),
    # the full tier's raised-level case: 157.6 Pa against 115.7 Pa, (157.6 - 115.7) / 115.7 = 0.3621
    ((157.6 - 115.7) / 115.7, 0.10, "is 36.2% above the analytic value (outside the 10% tolerance)"),
    # the paper's own: 82 against 115, (82 - 115) / 115 = -0.2870
    ((82 - 115) / 115, 0.10, "is 28.7% below the analytic value (outside the 10% tolerance)"),
    (0.0049, 0.005, "agrees with the analytic value within 0.5% (+0.5%)"),
    (0.0051, 0.005, "is 0.51% above the analytic value (outside the 0.5% tolerance)"),
    (-1.44, 0.05, "is 144.0% below the analytic value (outside the 5% tolerance)"),
    (None, 0.02, "cannot be compared with the analytic value (not run or failed)"),
    (float("nan"), 0.02, "cannot be compared with the analytic value (not run or failed)"),
]

# (value, limit, sense, limit text, expected phrase)
TARGETS = [
    (0.0014, 0.005, "below", "0.5%", "meets its target (below 0.5%)"),
    (0.27, 0.005, "below", "0.5%", "misses its target (below 0.5%)"),
    (71.0, 5.0, "above", "5 times", "meets its target (above 5 times)"),
    (3.0, 5.0, "above", "5 times", "misses its target (above 5 times)"),
    (5.0, 5.0, "above", "5 times", "misses its target (above 5 times)"),  # a strict bound
    (None, 5.0, "above", "5 times", "cannot be judged against its target (above 5 times; not run or failed)"),
]


class Verdicts(unittest.TestCase):
    def test_table(self):
        for rel, tolerance, expected in VERDICTS:
            with self.subTest(rel=rel, tolerance=tolerance):
                self.assertEqual(verdict(rel, tolerance, REF), expected)

    def test_targets(self):
        for value, limit, sense, text, expected in TARGETS:
            with self.subTest(value=value, sense=sense):
                self.assertEqual(target(value, limit, sense, text), expected)

    def test_bad_tolerance_or_sense_is_refused(self):
        for bad in (-0.01, None, float("inf")):
            with self.subTest(tolerance=bad), self.assertRaises(ValueError):
                verdict(0.01, bad, REF)
        with self.assertRaises(ValueError):
            target(1.0, 2.0, "under", "2")

    def test_relative(self):
        self.assertAlmostEqual(relative(157.6, 115.7), 41.9 / 115.7)
        self.assertAlmostEqual(relative(-3.0, -2.0), -0.5)  # below a negative reference is negative
        self.assertIsNone(relative(1.0, 0.0))
        self.assertIsNone(relative(None, 1.0))


class Discussion(unittest.TestCase):
    """The discussion built from a table: every run missing, then the settling rows of the full tier."""

    def table(self):
        with tempfile.TemporaryDirectory() as empty:
            table = rows(Runs(pathlib.Path(empty)))
        return table, {r["id"]: r for r in table}

    def text(self, table):
        return re.sub(r"<[^>]+>", "", " ".join(paper_discussion.paragraphs(table, quick=False)))

    def test_raised_level_verdict_states_its_tolerance_and_run(self):
        table, r = self.table()
        r["bottom_pressure_increase"].update(sph=157.6, analytic=115.7)
        text = self.text(table)
        self.assertIn("in the SPH run with the paper's model (block_settling_sph) the block raises the bottom "
                      "pressure by 157.6 Pa, which is 36.2% above the raised-level value of 115.7 Pa (outside the "
                      "10% tolerance)", text)
        self.assertNotIn("recovers", text)

    def test_every_verdict_word_carries_a_tolerance(self):
        table, r = self.table()
        r["bottom_pressure_increase"].update(sph=157.6, analytic=115.7)
        r["settling_velocity"].update(sph=0.0650, analytic=0.0681)
        r["pressure_difference"].update(sph=1518.4, analytic=1494.6)
        text = self.text(table)
        agrees = re.findall(r"agrees with", text)
        qualified = re.findall(r"agrees with [^;]*? within \d+(?:\.\d+)?% \([+-]\d+\.\d%\)", text)
        self.assertGreater(len(agrees), 0)
        self.assertEqual(len(agrees), len(qualified))
        outside = re.findall(r"is \d+(?:\.\d+)?% (?:above|below) [^;]*? \(outside the \d+(?:\.\d+)?% tolerance\)",
                             text)
        self.assertGreater(len(outside), 0)
        self.assertEqual(len(outside), len(re.findall(r"is \d+(?:\.\d+)?% (?:above|below) ", text)))
        for word in ("recovers", "falls short", "differs by", "close to"):
            self.assertNotIn(word, text)

    def test_missing_runs_say_so(self):
        table, _ = self.table()
        text = self.text(table)
        self.assertIn("cannot be compared with", text)
        self.assertNotIn("agrees", text.split("Tolerances of the verdicts")[0])


if __name__ == "__main__":
    unittest.main()
