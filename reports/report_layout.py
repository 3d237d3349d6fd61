"""The layout of the assembled report: a table of contents with anchors, and long tables moved to CSV files
linked from where they stood (the first rows kept in place)."""
import csv
import re

LONG_TABLE_ROWS = 40  # a table with more data rows than this moves to a CSV file
KEPT_ROWS = 8         # the rows it keeps in the report


def table_head(header):
    """A markdown table's first two lines (the header and the separator) from its column names (a list) or its
    header line ("| a | b |")."""
    names = [c.strip() for c in header.strip().strip("|").split("|")] if isinstance(header, str) else list(header)
    return ["| " + " | ".join(names) + " |", "|" + "---|" * len(names)]


def table(header, rows):
    """A markdown table (and a blank line after it) of the rows' values under the column names."""
    return table_head(header) + ["| " + " | ".join(map(str, row)) + " |" for row in rows] + [""]


def slug(title, taken):
    """A lower-case anchor of letters, digits and hyphens, unique among `taken` (which it joins)."""
    base = re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-") or "section"
    name, i = base, 2
    while name in taken:
        name, i = f"{base}-{i}", i + 1
    taken.add(name)
    return name


def with_contents(lines, before, depth=3):
    """The report's lines with an anchor before each heading of level 2 to `depth` and, before the line `before`
    (the first section's heading), a table of contents linking them."""
    taken, contents, body = set(), ["## Contents", ""], []
    for line in lines:
        match = re.match(r"^(#{2,6}) (.+)$", line)
        if match and len(match.group(1)) <= depth:
            name = slug(match.group(2), taken)
            body += [f'<a id="{name}"></a>', ""]
            contents.append("  " * (len(match.group(1)) - 2) + f"- [{match.group(2).strip()}](#{name})")
        body.append(line)
    at = body.index(before) - 2  # before the first heading's anchor
    return body[:at] + contents + [""] + body[at:]


def cells(row):
    return [c.strip() for c in row.strip().strip("|").split("|")]


def move_long_tables(lines, out, prefix="table"):
    """The lines with each table of more than LONG_TABLE_ROWS rows cut to its first KEPT_ROWS and a link to the
    whole table, written as OUT/PREFIX_N_HEADING.csv (N counting the tables moved). Returns (lines, files)."""
    result, files, i, heading = [], [], 0, "table"
    while i < len(lines):
        if lines[i].startswith("#"):
            heading = lines[i].lstrip("#").strip()
        if lines[i].startswith("|") and i + 1 < len(lines) and re.match(r"^\|[-:| ]+\|$", lines[i + 1].strip()):
            end = i + 2
            while end < len(lines) and lines[end].startswith("|"):
                end += 1
            rows = lines[i + 2:end]
            if len(rows) > LONG_TABLE_ROWS:
                name = f"{prefix}_{len(files) + 1}_{slug(heading, set())}.csv"
                with open(out / name, "w", newline="") as f:
                    writer = csv.writer(f)
                    writer.writerow(cells(lines[i]))
                    writer.writerows(cells(r) for r in rows)
                files.append(name)
                result += lines[i:i + 2 + KEPT_ROWS] + ["", f"*The first {KEPT_ROWS} of {len(rows)} rows; the whole "
                                                       f"table: [{name}]({name}).*"]
                i = end
                continue
        result.append(lines[i])
        i += 1
    return result, files


def demote(markdown, levels=1):
    """Headings one level down, so a section's own '#' title nests under the report's."""
    return "\n".join("#" * levels + line if line.startswith("#") else line for line in markdown.splitlines())


def demote_to(markdown, level):
    """Headings shifted so that the first is at the given level (the others keep their depth below it)."""
    first = next((len(line) - len(line.lstrip("#")) for line in markdown.splitlines() if line.startswith("#")), level)
    return demote(markdown, max(0, level - first))
