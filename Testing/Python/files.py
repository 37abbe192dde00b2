"""Shared by the Python tests: a pipeline's output written to a file and read back."""

import os
import tempfile


def write_and_read(port, writer, reader, name):
    """The output of `port` written by `writer` to a temporary file `name` and read back by
    `reader`: what a user of the file gets. Raises AssertionError if the writer fails."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, name)
        writer.SetInputConnection(port)
        writer.SetFileName(path)
        if writer.Write() != 1:
            raise AssertionError("could not write " + name)
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()
