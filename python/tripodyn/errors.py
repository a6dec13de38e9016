"""The exception of the runtime's algorithms (the C++ modules raise it)."""


class DynamicsError(RuntimeError):
    """A state where an algorithm has no result: a singular mass matrix,
    redundant contacts, no consistent contact set of an impact.

    status: the runtime's Status in words ("singular mass matrix", ...);
    index: the failing pivot's coordinate or contact, -1 if none;
    state: the row of a batch that failed, -1 for a call on one state.
    """

    def __init__(self, message, status="", index=-1, state=-1):
        super().__init__(message)
        self.status = status
        self.index = index
        self.state = state
