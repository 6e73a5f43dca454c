"""
graspling: infant-like reach-to-grasp learning from touch, on Bullet and ODE
"""
from __future__ import annotations
from . import physics
from . import body
from . import control
from . import scene
from . import vision
from . import learn
from . import touch
from . import experiment
__all__: list[str] = ['BackendError', 'ConcurrentUseError', 'ConfigError', 'Error', 'FormatError', 'MeshError', 'OutputError', 'PhaseError', 'StaleIdError', 'UnsupportedError', 'VERSION', 'body', 'control', 'experiment', 'learn', 'physics', 'scene', 'touch', 'vision']
class Error(RuntimeError):
    pass
class ConfigError(ValueError):
    pass
class MeshError(ConfigError):
    pass
class StaleIdError(Error):
    pass
class BackendError(LookupError):
    pass
class UnsupportedError(Error):
    pass
class ConcurrentUseError(Error):
    pass
class FormatError(ValueError):
    pass
class OutputError(Error):
    pass
class PhaseError(Error):
    pass
VERSION: str = '0.1.0'
