"""Runs the code examples of the user docs and checks that they do what the docs show.

Every fenced block of README.md and docs/**/*.md says by its language what it is: console
("$ " commands, each followed by the output it prints, compared when shown), sh (commands,
output not compared), python (run with this interpreter), json (must parse) or text (inert).
HTML comments before a block mark what is not run and why (<!-- not run: why -->), Python that
continues the page's earlier blocks (<!-- continues -->), files later commands read
(<!-- file: NAME -->) and output matched loosely (<!-- elided: why -->). The blocks of a page
run in order in one scratch directory. docs/internals/doc-tests.md is the full description;
anything the runner cannot run and that is not marked is a failure.
"""

import argparse
import difflib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^( {0,3})(```+|~~~+)\s*([A-Za-z0-9_+-]*)\s*$")
MARKER = re.compile(r"^\s*<!--\s*(not run|continues|file|elided)\s*(?::\s*(.*?))?\s*-->\s*$")
# What a command or a Python example starts with, to catch those hidden in inert blocks.
LOOKS_RUNNABLE = re.compile(
    r"^\s*(\$ |tfd |build/bin/tfd |tfd-designer |build/bin/tfd-designer |xvfb-run "
    r"|/usr/bin/python3 |python3 |import tfd|Utilities/)")
# VTK prints pipeline errors instead of raising them; a successful example must print none.
VTK_COMPLAINT = re.compile(r"^(ERROR|Warning|Generic Warning): In ", re.MULTILINE)
ERROR_LINE = re.compile(r"^tfd(-designer)?( [a-z]+)?: error: ")
LINK = re.compile(r"\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#+ +(.*?) *#* *$", re.MULTILINE)
TIMEOUT_S = 300


class Block:
    def __init__(self, path, line, language, lines, markers):
        self.path = path
        self.line = line
        self.language = language
        self.lines = lines
        self.markers = markers  # {name: argument}

    def where(self):
        return "%s:%d" % (self.path, self.line)

    def text(self):
        return "".join(l + "\n" for l in self.lines)


def parse_blocks(path, text):
    """The fenced blocks of a Markdown text, with the markers before them, and the first lines
    of its indented blocks that look like commands (returned as problems)."""
    blocks, problems = [], []
    lines = text.split("\n")
    i = 0
    previous_blank, indented = True, False
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            line = lines[i]
            if line.startswith("    ") and (previous_blank or indented):
                indented = True
                if LOOKS_RUNNABLE.match(line):
                    problems.append("%s:%d: a command in an indented block; fence it as "
                                    "console or sh, or as text if it is not one" % (path, i + 1))
            elif line.strip():
                indented = False
            previous_blank = not line.strip()
            i += 1
            continue
        indent, fence, language = m.group(1), m.group(2), m.group(3)
        markers = {}
        k = i - 1
        while k >= 0 and (lines[k].strip() == "" or MARKER.match(lines[k])):
            mm = MARKER.match(lines[k])
            if mm:
                markers[mm.group(1)] = mm.group(2) or ""
            k -= 1
        body = []
        j = i + 1
        while j < len(lines) and not (lines[j].strip().startswith(fence[0] * len(fence))
                                      and lines[j].strip().strip(fence[0]) == ""):
            body.append(lines[j][len(indent):] if lines[j].startswith(indent) else lines[j])
            j += 1
        blocks.append(Block(path, i + 1, language, body, markers))
        i = j + 1
        previous_blank, indented = False, False
    return blocks, problems


def without_blocks(text):
    """The text with its fenced blocks taken out (their hashes are no headings)."""
    return re.sub(r"^ {0,3}(```|~~~).*?^ {0,3}\1[`~]*[ \t]*$", "", text, flags=re.S | re.M)


def anchor(heading):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def broken_links(path, text):
    """Relative links of a page whose file, or heading, is not there."""
    problems = []
    # Brackets in code are no links.
    for target in LINK.findall(re.sub(r"`[^`\n]*`", "", without_blocks(text))):
        if re.match(r"^[a-z]+:", target):
            continue
        name, _, fragment = target.partition("#")
        linked = os.path.normpath(os.path.join(os.path.dirname(path), name)) if name else path
        if not os.path.exists(linked):
            problems.append("%s: link to %s: no such file" % (path, target))
        elif fragment and linked.endswith(".md"):
            with open(linked) as f:
                headings = HEADING.findall(without_blocks(f.read()))
            if fragment not in {anchor(h) for h in headings}:
                problems.append("%s: link to %s: no such heading" % (path, target))
    return problems


def console_steps(block):
    """(command, shown output lines) pairs of a console block; a command may continue over
    lines ending in a backslash."""
    steps = []
    for line in block.lines:
        if line.startswith("$ "):
            steps.append([line[2:], []])
        elif steps and steps[-1][0].endswith("\\") and not steps[-1][1]:
            steps[-1][0] += "\n" + line
        elif steps:
            steps[-1][1].append(line)
        else:
            return None
    return steps


def line_matches(shown, actual, elide):
    if not elide or "..." not in shown:
        return shown == actual
    pattern = ".*".join(re.escape(part) for part in shown.split("..."))
    return re.fullmatch(pattern, actual) is not None


def output_matches(shown, actual, elide):
    """Whether the printed lines are the shown ones; with elide, a line "..." stands for any
    number of lines."""
    if not shown:
        return not actual
    if elide and shown[0] == "...":
        return any(output_matches(shown[1:], actual[k:], elide) for k in range(len(actual) + 1))
    return bool(actual) and line_matches(shown[0], actual[0], elide) and \
        output_matches(shown[1:], actual[1:], elide)


def strip_lines(text):
    lines = [l.rstrip() for l in text.split("\n")]
    while lines and lines[-1] == "":
        lines.pop()
    return lines


class Page:
    """Runs the blocks of one Markdown page in its scratch directory."""

    def __init__(self, runner, path, blocks):
        self.runner = runner
        self.path = path
        self.blocks = blocks
        self.python_chain = ""

    def run(self, directory):
        failures = []
        for block in self.blocks:
            why = self.run_block(block, directory)
            if why:
                failures.append("%s: %s" % (block.where(), why))
        return failures

    def run_block(self, block, directory):
        if "not run" in block.markers:
            if not block.markers["not run"]:
                return "'not run' needs a reason: <!-- not run: why -->"
            self.runner.report("%s: not run (%s)" % (block.where(), block.markers["not run"]))
            return None
        if "file" in block.markers:
            name = block.markers["file"]
            if not name or os.path.isabs(name) or ".." in name.split("/"):
                return "'file' needs a relative name: <!-- file: NAME -->"
            with open(os.path.join(directory, name), "w") as f:
                f.write(block.text())
        if "elided" in block.markers and not block.markers["elided"]:
            return "'elided' needs a reason: <!-- elided: why -->"
        handler = {
            "console": self.run_console,
            "sh": self.run_sh,
            "python": self.run_python,
            "json": self.check_json,
            "text": self.check_text,
        }.get(block.language)
        if handler is None:
            return ("untagged block: say what it is (console, sh, python, json, text)"
                    if not block.language else
                    "cannot run a '%s' block; mark it <!-- not run: why -->" % block.language)
        why = handler(block, directory)
        if not why:
            self.runner.report("%s: ok (%s)" % (block.where(), block.language))
        return why

    def shell(self, command, directory):
        result = subprocess.run(["bash", "-c", command], cwd=directory, env=self.runner.env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                universal_newlines=True, timeout=TIMEOUT_S)
        return result.returncode, result.stdout

    def run_console(self, block, directory):
        steps = console_steps(block)
        if not steps:
            return "a console block starts with a '$ ' command"
        elide = "elided" in block.markers
        for command, shown in steps:
            if not elide and any("..." in line for line in shown):
                return ("'...' in the shown output of '%s'; say why it varies with "
                        "<!-- elided: why -->" % command)
            rc, out = self.shell(command, directory)
            actual = strip_lines(out)
            shown = strip_lines("\n".join(shown))
            should_fail = any(ERROR_LINE.match(line) for line in shown)
            if should_fail and rc == 0:
                return "'%s' succeeded; the docs show it failing" % command
            if not should_fail and rc != 0:
                return "'%s' exited with %d:\n%s" % (command, rc, out)
            # A command shown without output is checked by its exit status alone.
            if shown and not output_matches(shown, actual, elide):
                diff = "\n".join(difflib.unified_diff(shown, actual, "docs", "printed",
                                                      lineterm=""))
                return "'%s' printed something else than the docs show:\n%s" % (command, diff)
        return None

    def run_sh(self, block, directory):
        rc, out = self.shell("set -e\n" + block.text(), directory)
        if rc != 0:
            return "exited with %d:\n%s" % (rc, out)
        if VTK_COMPLAINT.search(out):
            return "printed VTK errors or warnings:\n%s" % out
        return None

    def run_python(self, block, directory):
        if "continues" in block.markers and not self.python_chain:
            return "'continues' but no python block before it on this page"
        code = (self.python_chain if "continues" in block.markers else "") + block.text()
        self.python_chain += block.text()
        result = subprocess.run([sys.executable, "-"], input=code, cwd=directory,
                                env=self.runner.env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, universal_newlines=True,
                                timeout=TIMEOUT_S)
        if result.returncode != 0:
            return "exited with %d:\n%s" % (result.returncode, result.stdout)
        if VTK_COMPLAINT.search(result.stdout):
            return "printed VTK errors or warnings:\n%s" % result.stdout
        return None

    def check_json(self, block, directory):
        try:
            json.loads(block.text())
        except ValueError as e:
            return "not valid JSON: %s" % e
        return None

    def check_text(self, block, directory):
        for line in block.lines:
            if LOOKS_RUNNABLE.match(line):
                return ("'%s' looks like a command or Python in a text block: fence it as "
                        "console, sh or python, or mark it <!-- not run: why -->" % line.strip())
        return None


class Runner:
    def __init__(self, args):
        self.args = args
        self.env = dict(os.environ)
        tfd_dir = os.path.dirname(os.path.abspath(args.tfd))
        self.env["PATH"] = tfd_dir + os.pathsep + self.env.get("PATH", "")
        if args.pythonpath:
            self.env["PYTHONPATH"] = args.pythonpath
        self.env["TFD_EXECUTABLE"] = os.path.abspath(args.tfd)
        self.lines = []
        self.shims = None
        if self.env.get("DISPLAY"):
            self.use_the_display()

    def use_the_display(self):
        """Under a display already (ctest run in xvfb-run), the docs' own `xvfb-run -a ...`
        runs its command on that display: a second X server started per block races with the
        other tests' for a server number, and one lost race aborts the block."""
        self.shims = tempfile.mkdtemp(prefix="tfd-docs-shims-")
        shim = os.path.join(self.shims, "xvfb-run")
        with open(shim, "w") as f:
            f.write("#!/bin/bash\n"
                    "# xvfb-run's options, dropped: the display is there already.\n"
                    "while [ $# -gt 0 ]; do\n"
                    "  case \"$1\" in\n"
                    "    -a|-w|--auto-servernum|--listen-tcp) shift ;;\n"
                    "    -s|-n|-e|-f|-p|--server-args|--server-num|--error-file|--auth-file"
                    "|--xauth-protocol|--wait) shift 2 ;;\n"
                    "    --*=*) shift ;;\n"
                    "    --) shift; break ;;\n"
                    "    *) break ;;\n"
                    "  esac\n"
                    "done\n"
                    "exec \"$@\"\n")
        os.chmod(shim, 0o755)
        self.env["PATH"] = self.shims + os.pathsep + self.env["PATH"]

    def report(self, line):
        self.lines.append(line)
        print(line)

    def scratch(self, parent):
        """A directory a user of the source and build trees would stand in."""
        directory = tempfile.mkdtemp(prefix="doc-", dir=parent)
        for name in ("Data", "Testing", "Utilities"):
            os.symlink(os.path.join(self.args.source_dir, name), os.path.join(directory, name))
        os.makedirs(os.path.join(directory, "build", "bin"))
        os.symlink(os.path.abspath(self.args.tfd), os.path.join(directory, "build", "bin", "tfd"))
        # The app, where it is built beside tfd (docs/designer.md).
        designer = os.path.join(os.path.dirname(os.path.abspath(self.args.tfd)), "tfd-designer")
        if os.path.exists(designer):
            os.symlink(designer, os.path.join(directory, "build", "bin", "tfd-designer"))
        if self.args.build_dir:
            os.symlink(os.path.join(os.path.abspath(self.args.build_dir), "lib"),
                       os.path.join(directory, "build", "lib"))
        os.makedirs(os.path.join(directory, "docs", "images"))
        return directory

    def pages(self):
        if self.args.files:
            return self.args.files
        found = [os.path.join(self.args.source_dir, "README.md")]
        for root, dirs, files in os.walk(os.path.join(self.args.source_dir, "docs")):
            dirs.sort()
            found += [os.path.join(root, f) for f in sorted(files) if f.endswith(".md")]
        return found

    def run(self):
        failures = []
        work = self.args.work_dir or tempfile.mkdtemp(prefix="tfd-docs-")
        os.makedirs(work, exist_ok=True)
        for path in self.pages():
            name = os.path.relpath(path, self.args.source_dir)
            with open(path) as f:
                text = f.read()
            blocks, problems = parse_blocks(name, text)
            failures += problems
            failures += [p.replace(path, name, 1) for p in broken_links(path, text)]
            if not blocks:
                continue
            directory = self.scratch(work)
            page_failures = Page(self, name, blocks).run(directory)
            if page_failures:
                self.report("%s: left in %s" % (name, directory))
            else:
                shutil.rmtree(directory)
            failures += page_failures
        self.failures = failures
        if self.shims:
            shutil.rmtree(self.shims, ignore_errors=True)
        for failure in failures:
            print("FAIL " + failure)
        print("%d block(s) passed or marked not run, %d failure(s)" % (
            sum(1 for l in self.lines if ": ok (" in l or ": not run (" in l), len(failures)))
        return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--source-dir", required=True, help="the source tree")
    parser.add_argument("--tfd", required=True, help="the built tfd program")
    parser.add_argument("--build-dir", help="the build tree (for build/lib in commands)")
    parser.add_argument("--pythonpath", help="PYTHONPATH for the examples (the tfd package)")
    parser.add_argument("--work-dir", help="where the scratch directories go")
    parser.add_argument("files", nargs="*", help="pages to check (default: README.md, docs/)")
    args = parser.parse_args()
    args.source_dir = os.path.abspath(args.source_dir)
    return Runner(args).run()


if __name__ == "__main__":
    sys.exit(main())
