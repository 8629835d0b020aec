"""What the plotting scripts share: opening a study cube and fixing its other axes with --select."""
import os
import sys

import xarray as xr


class Usage(Exception):
    """A mistake of the command line or the cube: printed as 'SCRIPT: message', exit status 2."""


def open_study(path, study):
    if not os.path.exists(path):
        raise Usage(f"{path}: no such file")
    ds = xr.open_dataset(path)
    if ds.attrs.get("study") != study:
        raise Usage(f"{path}: not a {study.replace('_', '-')} study cube (study = {ds.attrs.get('study')!r})")
    return ds


def select(ds, items):
    """ds.sel() of --select DIM=VALUE items (a number, or a label for a dimension of names)."""
    sel = {}
    for item in items:
        if "=" not in item:
            raise Usage(f"--select {item}: expected dim=value")
        dim, text = item.split("=", 1)
        if dim not in ds.dims:
            raise Usage(f"--select {item}: the cube has no dimension '{dim}' (it has: {', '.join(ds.dims)})")
        sel[dim] = text if ds[dim].dtype.kind in "OUS" else float(text)
    return ds.sel(sel)


def run(main, name):
    """Runs main(), turning a Usage error into 'NAME: message' on stderr and exit status 2."""
    try:
        main()
    except Usage as e:
        print(f"{name}: {e}", file=sys.stderr)
        sys.exit(2)
