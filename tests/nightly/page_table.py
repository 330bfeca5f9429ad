#!/usr/bin/env python3
"""The table under a heading of a site page (XHTML), as the page shows it: one line per row,
the chosen columns separated by tabs, the text unescaped (a reproduce command as a reader
copies it). Exit 1 when the page has no such heading or no table under it.

Usage: page_table.py PAGE HEADING COLUMN...
"""
import sys
import xml.etree.ElementTree as ET

XHTML = "{http://www.w3.org/1999/xhtml}"


def text_of(element):
    return "".join(element.itertext()).strip()


def table_under(root, heading):
    found = False
    for element in root.iter():
        tag = element.tag.replace(XHTML, "")
        if tag in ("h2", "h3") and text_of(element) == heading:
            found = True
        elif found and tag in ("h2", "h3"):
            return None  # the next section began: the heading's own has no table
        elif found and tag == "table":
            return element
    return None


def main():
    page, heading, columns = sys.argv[1], sys.argv[2], sys.argv[3:]
    table = table_under(ET.parse(page).getroot(), heading)
    if table is None:
        print(f"page_table: {page}: no table under the heading '{heading}'", file=sys.stderr)
        return 1
    rows = [[text_of(cell) for cell in row] for row in table.iter(XHTML + "tr")]
    header, body = rows[0], rows[1:]
    missing = [c for c in columns if c not in header]
    if missing:
        print(f"page_table: {page}: '{heading}' has no column {missing} ({header})", file=sys.stderr)
        return 1
    for row in body:
        print("\t".join(row[header.index(c)] for c in columns))
    return 0


if __name__ == "__main__":
    sys.exit(main())
