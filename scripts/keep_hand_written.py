"""Write a report from generated text, keeping the hand-written part of the report already there.

    python3 scripts/keep_hand_written.py REPORT SCRIPT < generated.md

The hand-written part is whatever follows the marker line naming SCRIPT, which the scripts that
regenerate a report (scripts/thin_bed_report.sh, scripts/modern_12mm_report.sh) write after the
generated text; a report without one gets an empty hand-written part.
"""
import sys

report, script = sys.argv[1], sys.argv[2]
marker = f"<!-- Written by hand from here on: {script} keeps it. -->"
generated = sys.stdin.read().rstrip("\n")
try:
    kept = open(report).read().split(marker, 1)[1]
except (FileNotFoundError, IndexError):
    kept = "\n"
open(report, "w").write(generated + "\n\n" + marker + kept)
