"""The doc test must be able to fail: pages with broken or unmarked examples, each run through
run_doc_examples.py, and the failure it must report."""

import argparse
import contextlib
import io
import os
import stat
import tempfile
import textwrap
import unittest

import run_doc_examples

FENCE = "```"


class Runner(unittest.TestCase):
    def run_page(self, markdown):
        """The failures of one page (a fake tfd on PATH that prints its arguments)."""
        with tempfile.TemporaryDirectory() as tmp:
            fake = os.path.join(tmp, "tfd")
            with open(fake, "w") as f:
                f.write('#!/bin/sh\necho "tfd $*"\n[ "$1" = fail ] && '
                        'echo "tfd fail: error: asked to" >&2 && exit 1\nexit 0\n')
            os.chmod(fake, os.stat(fake).st_mode | stat.S_IEXEC)
            for name in ("Data", "Testing", "Utilities"):
                os.mkdir(os.path.join(tmp, name))
            page = os.path.join(tmp, "page.md")
            with open(page, "w") as f:
                f.write(textwrap.dedent(markdown).replace("'''", FENCE))
            args = argparse.Namespace(source_dir=tmp, tfd=fake, build_dir=None,
                                      pythonpath=None, work_dir=os.path.join(tmp, "work"),
                                      files=[page])
            runner = run_doc_examples.Runner(args)
            with contextlib.redirect_stdout(io.StringIO()):
                runner.run()
            return "\n".join(runner.failures)

    def assertFailsWith(self, markdown, message):
        failures = self.run_page(markdown)
        self.assertIn(message, failures)

    def assertPasses(self, markdown):
        self.assertEqual(self.run_page(markdown), "")

    def test_output_as_shown_passes(self):
        self.assertPasses("""
            '''console
            $ tfd demo -o out
            tfd demo -o out
            $ echo printed but not shown
            '''
            """)

    def test_xvfb_run_uses_the_display_already_there(self):
        display = os.environ.get("DISPLAY")
        os.environ["DISPLAY"] = ":4711"
        try:
            self.assertPasses("""
                '''console
                $ xvfb-run -a -s "-screen 0 1280x1024x24" printenv DISPLAY
                :4711
                $ xvfb-run --server-args="-screen 0 64x64x24" -- echo run
                run
                '''
                """)
        finally:
            if display is None:
                del os.environ["DISPLAY"]
            else:
                os.environ["DISPLAY"] = display

    def test_other_output_fails(self):
        self.assertFailsWith("""
            '''console
            $ tfd topology field.vti
            tfd topology other.vti
            '''
            """, "printed something else than the docs show")

    def test_python_name_error_fails(self):
        self.assertFailsWith("""
            '''python
            seg.SetInputConnection(reader.GetOutputPort())
            '''
            """, "NameError: name 'seg' is not defined")

    def test_continued_python_sees_the_earlier_blocks(self):
        self.assertPasses("""
            '''python
            reader = 1
            '''

            <!-- continues -->
            '''python
            assert reader == 1
            '''
            """)
        self.assertFailsWith("""
            '''python
            reader = 1
            '''

            '''python
            assert reader == 1
            '''
            """, "NameError")

    def test_vtk_error_text_fails_a_python_block(self):
        self.assertFailsWith("""
            '''python
            import sys
            print("ERROR: In tfdStrokeSegmentation.cxx, line 1", file=sys.stderr)
            '''
            """, "printed VTK errors or warnings")

    def test_an_error_shown_must_happen(self):
        self.assertPasses("""
            '''console
            $ tfd fail now
            tfd fail now
            tfd fail: error: asked to
            '''
            """)
        self.assertFailsWith("""
            '''console
            $ tfd field x.json
            tfd field: error: x.json: cannot open
            '''
            """, "succeeded; the docs show it failing")
        self.assertFailsWith("""
            '''console
            $ tfd fail now
            '''
            """, "exited with 1")

    def test_unmarked_blocks_it_cannot_run_fail(self):
        self.assertFailsWith("""
            '''
            tfd demo
            '''
            """, "untagged block")
        self.assertFailsWith("""
            '''cpp
            int main() {}
            '''
            """, "cannot run a 'cpp' block")
        self.assertFailsWith("""
            '''text
            tfd field design.json -o field.vti
            '''
            """, "looks like a command or Python in a text block")
        self.assertFailsWith("""
            Run this:

                tfd field design.json -o field.vti
            """, "a command in an indented block")

    def test_not_run_needs_a_reason_and_runs_nothing(self):
        self.assertPasses("""
            <!-- not run: needs a file the user provides -->
            '''sh
            false
            '''
            """)
        self.assertFailsWith("""
            <!-- not run -->
            '''sh
            false
            '''
            """, "'not run' needs a reason")

    def test_elision_only_where_the_docs_say_why(self):
        page = """
            %s
            '''console
            $ echo "anisotropy 2.60109e-07 to 2.01314"; echo two; echo three
            anisotropy ... to 2.01314
            ...
            '''
            """
        self.assertPasses(page % "<!-- elided: the smallest value is rounding noise -->")
        self.assertFailsWith(page % "", "say why it varies")

    def test_files_and_json(self):
        self.assertPasses("""
            <!-- file: strokes.json -->
            '''json
            {"strokes": [{"points": [[1, 2]]}]}
            '''

            '''console
            $ cat strokes.json
            {"strokes": [{"points": [[1, 2]]}]}
            '''
            """)
        self.assertFailsWith("""
            '''json
            {"strokes": [}
            '''
            """, "not valid JSON")

    def test_broken_links_fail(self):
        self.assertPasses("""
            # A heading, with `code`

            [here](#a-heading-with-code) and [page](page.md#a-heading-with-code)
            """)
        self.assertFailsWith("[gone](missing.md)", "link to missing.md: no such file")
        self.assertFailsWith("# Title\n\n[there](#tfd-strokes)",
                             "link to #tfd-strokes: no such heading")


if __name__ == "__main__":
    unittest.main()
