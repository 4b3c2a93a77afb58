"""Every option of every cganrrt command's --help is in docs/cli.md's table for that command.

Usage: check_cli_doc.py CGANRRT DOCS_CLI_MD
"""
import re
import subprocess
import sys

COMMANDS = ["plan", "makemap", "datagen", "train", "eval", "bench", "calibrate"]


def help_options(cli, command):
    text = subprocess.run([cli, command, "--help"], capture_output=True, text=True,
                          check=True).stdout
    names = set()
    for line in text.split("\n"):
        m = re.match(r"^  (\S+)", line)
        if m and m.group(1).startswith("-"):
            names.update(n for n in m.group(1).split(",") if n.startswith("--"))
    names.discard("--help")
    return names


def documented(doc, command):
    m = re.search(r"^### Options of " + command + r"\n(.*?)(?=^#)", doc, re.M | re.S)
    if not m:
        return None
    names = set()
    for row in re.findall(r"^\| `([^`]+)` \|", m.group(1), re.M):
        names.update(n for n in row.split(",") if n.startswith("--"))
    return names


def main():
    cli, doc_path = sys.argv[1], sys.argv[2]
    with open(doc_path) as f:
        doc = f.read()
    missing = []
    for command in COMMANDS:
        options = help_options(cli, command)
        if not options:
            missing.append(f"{command}: --help lists no options")
            continue
        table = documented(doc, command)
        if table is None:
            missing.append(f"{command}: no '### Options of {command}' table")
            continue
        missing += [f"{command} {o}" for o in sorted(options - table)]
        missing += [f"{command} {o} (in the table, not in --help)" for o in sorted(table - options)]
    if missing:
        sys.exit("docs/cli.md and --help disagree:\n  " + "\n  ".join(missing))
    print("cli-doc-ok")


if __name__ == "__main__":
    main()
