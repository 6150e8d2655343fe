"""Packaging glue pyproject.toml cannot express: the top-level data folders ship inside the package.

experiments/, arenas/ and robots/ stay at the top of the checkout (where people edit them) and are installed as
legbots_cli/_data/<folder>/ (see legbots_cli/config/paths.py for the lookup rule).
"""

from pathlib import Path

from setuptools import find_packages, setup

HERE = Path(__file__).resolve().parent
DATA_FOLDERS = ("experiments", "arenas", "robots")

packages = find_packages(include=["legbots_cli", "legbots_cli.*"])
package_dir: dict[str, str] = {}
package_data: dict[str, list[str]] = {
    "legbots_cli": ["report/*.yaml", "report/paper/*.yaml", "gait/tables/*.parquet"]  # + the committed gait grids
}
exclude_package_data: dict[str, list[str]] = {}
for folder in DATA_FOLDERS:
    for d in sorted([HERE / folder, *(p for p in (HERE / folder).rglob("*") if p.is_dir())]):
        rel = d.relative_to(HERE)
        if "__pycache__" in rel.parts:
            continue
        name = "legbots_cli._data." + ".".join(rel.parts)
        packages.append(name)
        package_dir[name] = rel.as_posix()
        package_data[name] = ["*"]
        exclude_package_data[name] = ["*.py", "*.pyc"]  # data only: no script that imports the package ships as data

setup(
    packages=packages,
    package_dir=package_dir,
    package_data=package_data,
    exclude_package_data=exclude_package_data,
)
