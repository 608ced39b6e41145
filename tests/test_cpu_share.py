"""The embedded model's threads follow the cores the machine's other jobs leave (core/cpu_share, issue 47.2)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from prompted_explore.core import cpu_share
from prompted_explore.core.cpu_share import CONCURRENT_JOBS_ENV, JOBS_DIR_ENV, busy_job, live_jobs, thread_share

HOLD = "from prompted_explore.core.cpu_share import busy_job\nimport time\nwith busy_job():\n    print('noted', flush=True)\n    time.sleep(600)\n"


@pytest.fixture
def jobs(tmp_path, monkeypatch):
    """A jobs folder of this test's own, four CPUs, no fixed job count."""
    monkeypatch.setenv(JOBS_DIR_ENV, str(tmp_path / "jobs"))
    monkeypatch.delenv(CONCURRENT_JOBS_ENV, raising=False)
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 1, 2, 3})
    return tmp_path / "jobs"


def other_job() -> subprocess.Popen:
    """Another process running as a job (a note held until it is killed)."""
    proc = subprocess.Popen([sys.executable, "-c", HOLD], stdout=subprocess.PIPE, text=True, env=dict(os.environ))
    assert proc.stdout.readline().strip() == "noted"
    return proc


def test_a_lone_run_takes_every_core_and_shares_them_with_each_other_job(jobs):
    with busy_job():
        assert live_jobs() == {os.getpid()}
        assert thread_share("auto") == 4 and thread_share(2) == 2
        first = other_job()
        second = other_job()
        try:
            assert live_jobs() == {os.getpid(), first.pid, second.pid}
            assert thread_share("auto") == 1  # 4 CPUs // 3 jobs
            first.kill()
            first.wait()
            assert thread_share("auto") == 2  # its core is free from the next call on
        finally:
            for p in (first, second):
                p.kill()
                p.wait()
        assert thread_share("auto") == 4
    assert not list(jobs.iterdir())  # the note goes with the block


def test_a_killed_jobs_note_is_recognised_and_removed(jobs):
    job = other_job()
    (note,) = jobs.iterdir()
    assert note.name.startswith(f"{job.pid}-")
    os.kill(job.pid, signal.SIGKILL)  # no atexit, no finally: the note stays behind
    job.wait()
    assert note.exists()
    assert live_jobs() == set() and not note.exists()
    assert thread_share("auto") == 4


def test_a_reused_pid_is_not_the_job_that_noted_it(jobs):
    """A note names its process's start time: a later process with the same id is not that job."""
    jobs.mkdir()
    (jobs / f"{os.getpid()}-1").touch()  # this pid, but "started" at tick 1
    assert live_jobs() == set()
    assert not (jobs / f"{os.getpid()}-1").exists()


def test_the_process_is_counted_once_whether_it_holds_a_note_or_not(jobs):
    job = other_job()
    try:
        assert thread_share("auto") == 2  # a benchmark beside one run: two jobs
        with busy_job(), busy_job():  # nested: one note
            assert len(list(jobs.iterdir())) == 2
            assert thread_share("auto") == 2
        assert len(list(jobs.iterdir())) == 1
    finally:
        job.kill()
        job.wait()


def test_a_fixed_job_count_overrides_the_notes(jobs, monkeypatch):
    monkeypatch.setenv(CONCURRENT_JOBS_ENV, "3")
    with busy_job():
        assert thread_share("auto") == 1 and thread_share(2) == 1
    monkeypatch.setenv(CONCURRENT_JOBS_ENV, "not a number")
    assert thread_share("auto") == 4
    with pytest.raises(ValueError, match="auto or a count"):
        thread_share(0)


def test_a_forked_child_leaves_its_parents_note(jobs):
    with busy_job():
        pid = os.fork()
        if pid == 0:  # the child: what its atexit would do
            cpu_share._release()
            os._exit(0)
        os.waitpid(pid, 0)
        assert len(list(jobs.iterdir())) == 1


def test_the_embedded_model_takes_a_freed_core_from_its_next_call(jobs, env, monkeypatch):
    """The real model in a 2-CPU share: one thread while another job runs, two from the call after it ends, and
    the answers the same (the thread count changes no logits)."""
    from prompted_explore.guidance.embedded import make_handler
    from prompted_explore.guidance.prompt import PromptTemplate, flatten

    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 1})
    handler = make_handler(n_threads="auto", n_ctx=2048, prompt_lookup=True, seed=0, pruned_vocab=True,
                           key_constraint=True, prompt="compact_v1")
    tpl = PromptTemplate.load("compact_v1")
    prompts = [flatten(tpl.messages(env.reset(seed=800 + i)[1]["abstraction"])) for i in range(3)]
    try:
        with busy_job():
            job = other_job()
            try:
                beside = handler._greedy(prompts[0], 64)
                assert handler.last_threads == 1 and handler._pruned[0].n_threads == 1
            finally:
                job.kill()
                job.wait()
            time.sleep(0.01)
            alone = [handler._greedy(p, 64) for p in prompts]
            assert handler.last_threads == 2 and handler._pruned[0].n_threads == 2
        assert alone[0] == beside
    finally:
        handler.close()


def test_each_proposal_records_the_threads_it_was_answered_on(jobs, env, tmp_path, monkeypatch):
    from prompted_explore.guidance.factory import build_proposer, load_proposer_config

    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 1})
    prop = build_proposer(load_proposer_config("embedded"), tmp_path, cache_path=tmp_path / "cache.sqlite")
    scene = env.reset(seed=810)[1]["abstraction"]
    job = other_job()
    try:
        assert prop.propose(scene).threads == 1
    finally:
        job.kill()
        job.wait()
    again = prop.propose(scene)
    assert again.cache_hit and again.threads is None  # no model ran
    prop.close()
    records = [json.loads(line) for line in (tmp_path / "proposals.jsonl").read_text().splitlines()]
    assert [r["threads"] for r in records] == [1, None]


def test_a_jobs_folder_that_cannot_be_made_warns_and_the_run_goes_on(tmp_path, monkeypatch, caplog):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    monkeypatch.setenv(JOBS_DIR_ENV, str(blocker / "jobs"))
    monkeypatch.delenv(CONCURRENT_JOBS_ENV, raising=False)
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 1})
    with caplog.at_level("WARNING"), busy_job():
        assert thread_share("auto") == 2  # this process alone
    assert "cannot note this job" in caplog.text
