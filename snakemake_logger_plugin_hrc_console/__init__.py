"""A Snakemake logger plugin for a console a person can read (`--logger hrc-console`).

One line per finished job with a running count and its wall time ("37/90 table table_A_4
1.2 s"), the plan as one line, errors with the job's log file; everything else stays in
Snakemake's own log (.snakemake/log/), which its default file handler still writes.
Snakemake discovers logger plugins by module name (snakemake_logger_plugin_*), so this
package lives at the top level of the project.
"""

from __future__ import annotations

import sys
import time
from logging import WARNING, LogRecord

from snakemake_interface_logger_plugins.base import LogHandlerBase
from snakemake_interface_logger_plugins.common import LogEvent

# wildcards that name the job well enough on their own (the rest are shown as key=value)
PLAIN_WILDCARDS = ("table", "figure", "model", "experiment", "condition", "dyadic_condition")


def _job_name(rule: str, wildcards: dict) -> str:
    shown = [str(v) if k in PLAIN_WILDCARDS else f"{k}={v}" for k, v in (wildcards or {}).items()]
    return " ".join([rule, *shown])


class LogHandler(LogHandlerBase):
    def __post_init__(self) -> None:
        self.jobs: dict[int, tuple[str, float]] = {}
        self.done = 0
        self.total = 0
        self.stream = sys.stderr
        self.tty = self.stream.isatty()

    def _print(self, text: str) -> None:
        # clear a progress bar a running job may have left on the line
        self.stream.write(("\r\033[K" if self.tty else "") + text + "\n")
        self.stream.flush()

    def emit(self, record: LogRecord) -> None:
        event = getattr(record, "event", None)
        if event == LogEvent.RUN_INFO:
            stats = dict(getattr(record, "stats", {}) or {})
            self.total = int(stats.pop("total", sum(stats.values())))
            parts = ", ".join(f"{rule} {n}" for rule, n in stats.items())
            verb = "would run" if self.common_settings.dryrun else "to run"
            self._print(f"{self.total} jobs {verb}: {parts}")
        elif event == LogEvent.JOB_INFO:
            name = _job_name(record.rule_name, record.wildcards)
            self.jobs[record.jobid] = (name, time.monotonic())
            if self.common_settings.dryrun:
                self._print(f"  {name}: {record.reason}")
        elif event == LogEvent.JOB_FINISHED:
            self.done += 1
            name, start = self.jobs.pop(record.job_id, (f"job {record.job_id}", time.monotonic()))
            width = len(str(self.total or self.done))
            self._print(
                f"{self.done:>{width}}/{self.total or '?'} {name} {time.monotonic() - start:.1f} s"
            )
        elif event == LogEvent.PROGRESS:
            self.total = record.total
        elif event == LogEvent.JOB_ERROR:
            name = self.jobs.pop(record.jobid, (record.rule_name, 0.0))[0]
            logs = ", ".join(record.log) or "no log"
            self._print(f"FAILED {name} (log: {logs})")
        elif event in (LogEvent.ERROR, None) and (
            record.levelno >= WARNING or record.getMessage().startswith("Nothing to be done")
        ):
            self._print(record.getMessage())

    @property
    def writes_to_stream(self) -> bool:
        return True

    @property
    def writes_to_file(self) -> bool:
        return False

    @property
    def has_filter(self) -> bool:
        return True

    @property
    def has_formatter(self) -> bool:
        return True

    @property
    def needs_rulegraph(self) -> bool:
        return False
