"""Executed notebooks are byte-reproducible: split stdout/stderr streams are merged."""
import multiprocessing
import time

import nbformat

from gaitlab.core.notebook import _merge_streams, execute

# prints in bursts with pauses longer than the kernel's flush interval, so that
# one cell's stdout arrives as several stream messages, differently each run
NOTEBOOK = '''# %%
import sys, time
for i in range(6):
    print("line", i)
    sys.stdout.flush()
    time.sleep(0.12 * (i % 2))
print("to stderr", file=sys.stderr)
print("after")
'''


def test_merge_streams_joins_consecutive_outputs_of_one_name():
    outs = [nbformat.v4.new_output("stream", name="stdout", text="a\n"),
            nbformat.v4.new_output("stream", name="stdout", text="b\n"),
            nbformat.v4.new_output("stream", name="stderr", text="e\n"),
            nbformat.v4.new_output("stream", name="stdout", text="c\n"),
            nbformat.v4.new_output("display_data", data={"text/plain": "x"}),
            nbformat.v4.new_output("stream", name="stdout", text=["d", "\n"])]
    merged = _merge_streams(outs)
    assert [(o.output_type, o.get("name"), o.get("text")) for o in merged] == [
        ("stream", "stdout", "a\nb\nc\n"), ("stream", "stderr", "e\n"),
        ("display_data", None, None), ("stream", "stdout", ["d", "\n"])]


def _burn(seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_notebook_bytes_equal_under_load(tmp_path):
    src = tmp_path / "nb.py"
    src.write_text(NOTEBOOK)
    outs = []
    for run in range(2):
        # the second run competes with a CPU burner: the kernel's flush timing shifts
        burner = multiprocessing.Process(target=_burn, args=(30.0,)) if run else None
        if burner:
            burner.start()
        try:
            execute(src, tmp_path / f"run{run}.ipynb", tmp_path / f"run{run}.html")
        finally:
            if burner:
                burner.terminate()
                burner.join()
        outs.append(((tmp_path / f"run{run}.ipynb").read_bytes(), (tmp_path / f"run{run}.html").read_bytes()))
    assert outs[0] == outs[1]
    nb = nbformat.reads(outs[0][0].decode(), as_version=4)
    streams = [o for o in nb.cells[0].outputs if o.output_type == "stream"]
    assert [o.name for o in streams] == ["stdout", "stderr"]
    assert streams[0].text == "".join(f"line {i}\n" for i in range(6)) + "after\n"
