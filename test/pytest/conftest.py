"""Shared pytest settings: a passing test's temporary folder is removed when it ends.

Several tests write model files of a few hundred MB (an AlexNet-sized CNN); pytest 7.2 keeps every
test's folder until three runs later, so one run of the suite held about 4 GB of disk. A failing
test's folder stays for inspection, as does everything when the run as a whole fails."""
import shutil

import pytest


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    setattr(item, "bala_report_" + report.when, report)


@pytest.fixture
def tmp_path(tmp_path, request):
    yield tmp_path
    reports = [getattr(request.node, "bala_report_" + when, None) for when in ("setup", "call")]
    if all(report is not None and report.passed for report in reports):
        shutil.rmtree(tmp_path, ignore_errors=True)


def pytest_sessionfinish(session, exitstatus):
    """Module-scoped folders (corpora, trained tiny models) go too once every test passed."""
    factory = getattr(session.config, "_tmp_path_factory", None)
    if exitstatus == 0 and factory is not None and factory._basetemp is not None:
        shutil.rmtree(factory._basetemp, ignore_errors=True)
