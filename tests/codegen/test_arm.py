"""The export on ARM: built for a Cortex-M4 with its single-precision FPU, and run under qemu-arm.

- Cortex-M4 (`arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16`,
  `--real float`): every function of the header builds with every warning an error, needs no
  outside symbol (no soft-float or libgcc call: the FPU does every operation) and has no
  conditional branch (`b<cc>`, `cbz`, `cbnz`; IT-predicated moves are not branches);
- ARM hard-float Linux (`arm-linux-gnueabihf-gcc -static`, run by `qemu-arm` in user mode): the
  boundary differential check of test_differential (boundary.Judge) on a fixed batch of points,
  both formats, so single-precision hard-float behaviour is tested, not assumed.

Where a toolchain or qemu is missing, the test that needs it skips with that reason.
"""

from __future__ import annotations

import re
import shutil

import pytest

from cips_verify.codegen.c_printer import abi_unit

from .boundary import Judge, sample
from .conftest import PER_SPEC, STRICT, run, write

M4 = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"]
THUMB_BRANCH = re.compile(r"^\s+(b(?:eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)(?:\.[nw])?|cbn?z)\s", re.MULTILINE)
EXAMPLES = 60  # hypothesis examples per spec and format (fewer where the boundary has few points), each 13-23 points

DRIVER = """#include <stdio.h>
#include "{prefix}.h"

/* reads lines "k x_0 ... x_n-1" (k the test, hex floats) and prints one 0/1 answer per line */
int main(void)
{{
    int k;
    {real} x[{n}];
    while (scanf("%d", &k) == 1) {{
        int i;
        bool says = false;
        for (i = 0; i < {n}; ++i) {{
            if (scanf("{conversion}", &x[i]) != 1) {{
                return 2;
            }}
        }}
{dispatch}
        printf("%d\\n", says ? 1 : 0);
    }}
    return 0;
}}
"""


def _tool(name: str, package: str) -> str:
    path = shutil.which(name)
    if path is None:
        pytest.skip(f"{name} is not installed: the ARM test did NOT run (apt-get install {package}; .ci/run installs it)")
    return path


@pytest.mark.parametrize("name", PER_SPEC)
def test_cortex_m4_build_uses_the_fpu_and_does_not_branch(name, plan_of, tmp_path):
    gcc = _tool("arm-none-eabi-gcc", "gcc-arm-none-eabi")
    p = plan_of(name, "float")
    write(p, tmp_path)
    source = tmp_path / "abi.c"
    source.write_text(abi_unit(p))
    obj = tmp_path / "abi.o"
    run([gcc, *STRICT, *M4, "-O2", "-c", str(source), "-o", str(obj)])
    symbols = run([shutil.which("arm-none-eabi-nm") or "arm-none-eabi-nm", str(obj)]).stdout.split("\n")
    undefined = [s for s in symbols if s.strip().startswith("U ")]
    assert undefined == [], f"{name}: the Cortex-M4 object calls outside code (soft float?): {undefined}"
    assembly = run([gcc, *STRICT, *M4, "-O2", "-S", "-o", "-", str(source)]).stdout
    assert "vcmpe.f32" in assembly or "vcmp.f32" in assembly  # the comparisons run on the FPU
    branches = THUMB_BRANCH.findall(assembly)
    assert not branches, f"{name}: conditional branches {branches} in the Cortex-M4 code"


def _dispatch(p) -> str:
    args = ", ".join(f"x[{i}]" for i in range(len(p.coordinates)))
    return (
        "\n".join(
            f"        {'if' if k == 0 else '} else if'} (k == {k}) {{\n            says = {p.names.prefix}_in_{m.name}({args});"
            for k, m in enumerate(p.tests)
        )
        + "\n        }"
    )


@pytest.mark.slow
@pytest.mark.parametrize("real", ["float", "double"])
@pytest.mark.parametrize("name", PER_SPEC)
def test_boundary_differential_on_arm_hard_float_under_qemu(name, real, report_of, plan_of, exact, tmp_path):
    gcc = _tool("arm-linux-gnueabihf-gcc", "gcc-arm-linux-gnueabihf libc6-dev-armhf-cross")
    qemu = _tool("qemu-arm", "qemu-user")
    report, p = report_of(name), plan_of(name, real)
    write(p, tmp_path)
    (tmp_path / "driver.c").write_text(
        DRIVER.format(
            prefix=p.names.prefix,
            real=p.fmt.c_type,
            n=len(p.coordinates),
            conversion="%a" if real == "float" else "%la",
            dispatch=_dispatch(p),
        )
    )
    exe = tmp_path / "driver"
    run([gcc, *STRICT, "-O2", "-mfloat-abi=hard", "-static", str(tmp_path / "driver.c"), "-o", str(exe)])
    judge = Judge(report, p, exact)
    points = sample(judge, EXAMPLES)
    index = {m.name: k for k, m in enumerate(p.tests)}
    lines = "".join(f"{index[test]} " + " ".join(x.hex() for x in point) + "\n" for test, point in points)
    answers = run([qemu, str(exe)], input=lines).stdout.split()
    assert len(answers) == len(points) > 0
    errors = [e for (test, point), a in zip(points, answers) if (e := judge.error(test, point, a == "1"))]
    assert not errors, f"{name} ({real}, ARM under qemu): {len(errors)} wrong answers, e.g. {errors[:3]}"
