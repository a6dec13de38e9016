"""tripodyn: the generated dynamics of legged robots, from Python.

    import numpy as np
    import tripodyn

    m = tripodyn.models.tripod15()      # a bundled model, or one of your own (tripodyn_add_model(... PYTHON))
    q = np.zeros(m.nq)
    D = m.mass_matrix(q)                 # (15, 15)
    tau = m.inverse_dynamics(q, q, q)    # (15,); a batch (N, 15) of states gives (N, 15)

Every function takes numpy float64 arrays, one state of shape (nq,) or a
batch (N, nq), and returns new arrays; a wrong shape, dtype or a non-finite
value is a ValueError, a singular state a tripodyn.DynamicsError.
"""

from tripodyn import models
from tripodyn.errors import DynamicsError

__all__ = ["models", "DynamicsError"]
