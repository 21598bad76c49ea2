"""The closing line of `make test` must count what ran, and never hide a failure."""
import os
import sys
import textwrap

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from junit_summary import count_file, main  # noqa: E402


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return str(path)


def test_counts_pass_fail_skip(tmp_path):
    path = write(tmp_path, "a.xml", """\
        <testsuite name="s" tests="4">
          <testcase classname="A" name="ok"/>
          <testcase classname="A" name="bad"><failure message="x"/></testcase>
          <testcase classname="A" name="err"><error message="y"/></testcase>
          <testcase classname="A" name="skip"><skipped/></testcase>
        </testsuite>""")
    passed, failed, skipped, failures = count_file(path)
    assert (passed, failed, skipped) == (1, 2, 1)
    assert any("A.bad" in f for f in failures)


def test_gtest_notrun_is_skipped(tmp_path):
    path = write(tmp_path, "g.xml", """\
        <testsuites><testsuite name="G">
          <testcase name="t1" status="run" classname="G"/>
          <testcase name="DISABLED_t2" status="notrun" classname="G"/>
        </testsuite></testsuites>""")
    assert count_file(path)[:3] == (1, 0, 1)


def test_unreadable_file_is_a_failure(tmp_path):
    path = write(tmp_path, "broken.xml", "<testsuite><testcase")
    assert count_file(path)[1] == 1


def test_suite_level_error_without_cases_is_a_failure(tmp_path):
    path = write(tmp_path, "r.xml", '<testsuite name="rostest" tests="1" errors="1" failures="0"/>')
    assert count_file(path)[1] == 1


def test_main_prints_closing_line_and_exit_code(tmp_path, capsys):
    write(tmp_path, "a.xml", '<testsuite><testcase classname="A" name="ok"/></testsuite>')
    assert main([str(tmp_path)]) == 0
    assert capsys.readouterr().out.strip().splitlines()[-1] == "1 passed, 0 failed, 0 skipped"
    write(tmp_path, "b.xml", '<testsuite><testcase classname="B" name="x"><failure/></testcase></testsuite>')
    assert main([str(tmp_path)]) == 1
    assert capsys.readouterr().out.strip().splitlines()[-1] == "1 passed, 1 failed, 0 skipped"


def test_no_tests_at_all_fails(tmp_path, capsys):
    assert main([str(tmp_path)]) == 1
    assert "0 passed, 1 failed" in capsys.readouterr().out
