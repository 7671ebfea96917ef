"""Memory safety in CI: ASan+UBSan builds of every FMU run the fmpy cross-check
suite and fmi-sim (CS) with no report, and the gl_check driver (instantiate/free cycles, state
round trips, misuse) leaks nothing.  The sanitizers are shown to be live by a
planted leak and a planted overflow."""
import subprocess

import pytest

from gaitlab.fmi.registry import available_models
from gaitlab.fmi.sanitize import CHECK_FLAGS, run_check, sanitize

pytestmark = [pytest.mark.slow, pytest.mark.usefixtures("fmisim_installed")]


@pytest.mark.parametrize("name", ["ball", *available_models()])
def test_sanitizer_clean(name, tmp_path):
    res = sanitize(name, tmp_path / name, cycles=20)
    assert res["crosscheck"]["reports"] == [] and res["crosscheck"]["crosscheck_passed"], res["crosscheck"]["stderr"]
    assert res["fmisim_cs"]["passed"] and res["fmisim_cs"]["reports"] == []
    lc = res["leak_check"]
    assert lc["reports"] == [] and lc["returncode"] == 0, lc["stderr"]
    assert "0 failed checks" in lc["stdout"]
    assert res["passed"]


@pytest.mark.parametrize("bug, kind", [
    ("static void *volatile sink; sink = malloc(64); sink = 0;", ("LeakSanitizer",)),
    ("char *p = malloc(argc); p[argc + 1] = 1; printf(\"%d\", p[argc + 1]); free(p);", ("heap-buffer-overflow",)),
])
def test_sanitizers_are_live(bug, kind, tmp_path):
    src = tmp_path / "bug.c"
    src.write_text("#include <stdio.h>\n#include <stdlib.h>\nint main(int argc, char **argv) { (void)argv; "
                   + bug + " return 0; }\n")
    exe = tmp_path / "bug"
    subprocess.run(["cc", *[f for f in CHECK_FLAGS if f != "-Werror"], str(src), "-o", str(exe)], check=True)
    logs = tmp_path / "logs"
    logs.mkdir()
    res = run_check(exe, 0, 0.0, logs)
    assert res["returncode"] != 0
    assert any(k in r for r in res["reports"] for k in kind)
