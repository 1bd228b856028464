"""The benchmarks in their --smoke size: every row is produced (no timing asserted)."""
from benchmarks.harness import bench_modules, measure, table


def test_every_benchmark_row_runs_in_smoke_size():
    results = measure(size=32, repeats=1)
    assert len(results) >= len(bench_modules())
    text = table(results, 32)
    for m in results:
        assert m.ours_s > 0 and m.theirs_s > 0
        assert f"| {m.row.name} |" in text


def test_grading_benchmark_runs_in_smoke_size():
    from benchmarks.grading import measure, table

    times = measure(count=4)
    assert set(times) == {"stock", "ours-j1", "ours-j1-nosandbox", "ours-j2"}
    assert all(t > 0 for t in times.values())
    text = table(times, 4)
    assert "sandbox overhead" in text and "speed-up" in text
