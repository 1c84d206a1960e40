"""Reading a vdem end state (`outputs.end_state`, framework/io/end_state.hpp) in the benchmark and
validation scripts: its columns, from the header's `# read it with` line, and its rows as text
(so that a copy writes the same numbers)."""
import re
import sys


def read_end_state(path):
    """(columns, rows): the column names and each particle's words; exits naming the file if
    it has no header."""
    columns, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("# read it with"):
                columns = re.search(r"columns: \[([^\]]*)\]", line).group(1).split(", ")
            elif not line.startswith("#") and line.strip():
                rows.append(line.split())
    if columns is None:
        sys.exit(f"{path} has no '# read it with' header line: not a vdem end state")
    return columns, rows
