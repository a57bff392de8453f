"""Run every benchmark in bench/ in turn (`make bench`); each prints its own results."""
import runpy
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

if __name__ == "__main__":
    names = sys.argv[1:] or sorted(p.stem for p in HERE.glob("*.py") if p.stem != "run_all")
    for name in names:
        print(f"== bench/{name}.py", flush=True)
        runpy.run_path(str(HERE / f"{name}.py"), run_name="__main__")
