"""The console logger plugin turns Snakemake's records into one line per finished job."""

import io
import logging
from types import SimpleNamespace

from snakemake_interface_logger_plugins.common import LogEvent

from snakemake_logger_plugin_hrc_console import LogHandler


def _record(event=None, level=logging.INFO, msg="", **fields):
    record = logging.LogRecord("snakemake", level, __file__, 1, msg, None, None)
    record.event = event
    record.__dict__.update(fields)
    return record


def _handler(dryrun=False):
    handler = LogHandler(SimpleNamespace(dryrun=dryrun), None)
    handler.stream, handler.tty = io.StringIO(), False
    return handler


def test_one_line_per_finished_job_with_a_running_count():
    handler = _handler()
    handler.emit(_record(LogEvent.RUN_INFO, stats={"table": 2, "ledger": 1, "total": 3}))
    for jobid, (rule, wildcards) in enumerate(
        [("table", {"table": "table_A_1"}), ("table", {"table": "table_A_2"}), ("ledger", {})]
    ):
        handler.emit(
            _record(LogEvent.JOB_INFO, jobid=jobid, rule_name=rule, wildcards=wildcards, reason="")
        )
        handler.emit(_record(msg="Select jobs to execute..."))  # chatter is not shown
        handler.emit(_record(LogEvent.JOB_FINISHED, job_id=jobid))
        handler.emit(_record(LogEvent.PROGRESS, done=jobid + 1, total=3))
    lines = handler.stream.getvalue().splitlines()
    assert lines[0] == "3 jobs to run: table 2, ledger 1"
    assert [line.rsplit(" ", 2)[0] for line in lines[1:]] == [
        "1/3 table table_A_1",
        "2/3 table table_A_2",
        "3/3 ledger",
    ]
    assert all(line.endswith(" s") for line in lines[1:])


def test_errors_and_warnings_are_shown_with_the_log():
    handler = _handler()
    handler.emit(
        _record(
            LogEvent.JOB_INFO,
            jobid=7,
            rule_name="fit_policy",
            wildcards={"model": "distance"},
            reason="",
        )
    )
    handler.emit(
        _record(
            LogEvent.JOB_ERROR,
            level=logging.ERROR,
            jobid=7,
            rule_name="fit_policy",
            log=["logs/fit_policy_distance.log"],
        )
    )
    handler.emit(_record(level=logging.ERROR, msg="Exiting because a job execution failed."))
    assert handler.stream.getvalue().splitlines() == [
        "FAILED fit_policy distance (log: logs/fit_policy_distance.log)",
        "Exiting because a job execution failed.",
    ]


def test_a_dry_run_lists_each_job_with_its_reason():
    handler = _handler(dryrun=True)
    handler.emit(_record(LogEvent.RUN_INFO, stats={"report": 1, "total": 1}))
    handler.emit(
        _record(
            LogEvent.JOB_INFO,
            jobid=1,
            rule_name="report",
            wildcards={},
            reason="Params have changed since last execution",
        )
    )
    assert handler.stream.getvalue().splitlines() == [
        "1 jobs would run: report 1",
        "  report: Params have changed since last execution",
    ]
