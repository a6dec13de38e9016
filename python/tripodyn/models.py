"""The generated models: tripodyn.models.<name>() is a new model object.

The bundled models' modules live in this package (tripodyn_model_<name>);
a model of your own built with tripodyn_add_model(... PYTHON) is a
top-level module tripodyn_model_<name> in its build folder's python/ (put
that folder on sys.path or PYTHONPATH).
"""

import importlib
import pathlib
import pkgutil


def module(name):
    """The compiled module of model `name`; ImportError listing the models found if there is none."""
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"model name: expected an identifier, got {name!r}")
    for qualified in (f"tripodyn.tripodyn_model_{name}", f"tripodyn_model_{name}"):
        try:
            return importlib.import_module(qualified)
        except ModuleNotFoundError as e:
            if e.name != qualified:
                raise
    raise ImportError(f"tripodyn: no model '{name}' (found: {', '.join(available()) or 'none'}); a model of your own "
                      f"needs tripodyn_add_model(... PYTHON) and its build folder's python/ on PYTHONPATH")


def available():
    """The names of the models importable now: the bundled ones, then those on sys.path."""
    prefix = "tripodyn_model_"
    here = [m.name for m in pkgutil.iter_modules([str(pathlib.Path(__file__).parent)])]
    found = [m.name for m in pkgutil.iter_modules()]
    names = [n[len(prefix):] for n in here + found if n.startswith(prefix)]
    return sorted(set(names), key=names.index)


def __getattr__(name):
    if name.startswith("__"):
        raise AttributeError(name)
    try:
        return module(name).Model
    except ImportError as e:
        raise AttributeError(str(e)) from None


def __dir__():
    return sorted(list(globals()) + available())
