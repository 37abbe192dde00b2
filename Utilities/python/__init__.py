"""TFD, the Tensor Field Design toolkit, for VTK pipelines in Python.

    import tfd
    design = tfd.tfdDesign()
    design.LoadDefault()
    field = tfd.tfdDesignField()
    field.SetDesign(design)
    field.Update()

Every filter is a vtkAlgorithm; connect it to VTK readers, writers and filters as usual.
"""

from .tfdFiltersDesign import *  # noqa: F401,F403
from .tfdFiltersTopology import *  # noqa: F401,F403
from .tfdFiltersEditing import *  # noqa: F401,F403
from .tfdFiltersLineSingularity import *  # noqa: F401,F403
from .tfdFiltersSurface import *  # noqa: F401,F403
from .tfdFiltersPainterly import *  # noqa: F401,F403
from .tfdRenderingIBFV import *  # noqa: F401,F403

__version__ = "@PROJECT_VERSION@"
