"""
The retina: the target's location as seen.
"""
from __future__ import annotations
import graspling._graspling.physics
import graspling._graspling.scene
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Retina', 'RetinaFrame', 'RetinaSpec', 'Visibility']
class Visibility:
    """
    Whether, and why not, the retina sees a target.
    
    Members:
    
      seen : the whole projection is inside the image
    
      outside_fov : no pixel of it falls in the image
    
      partly_outside : it crosses the image border: its centroid would be biased
    
      behind : part of it is behind the camera or nearer than RetinaSpec.near
    
      too_small : its projection covers no pixel centre
    """
    __members__: typing.ClassVar[dict[str, Visibility]]
    behind: typing.ClassVar[Visibility]
    outside_fov: typing.ClassVar[Visibility]
    partly_outside: typing.ClassVar[Visibility]
    seen: typing.ClassVar[Visibility]
    too_small: typing.ClassVar[Visibility]
    @typing.overload
    def __eq__(self, other: Visibility) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Visibility) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class RetinaSpec:
    """
    The fixed camera above the arm: position (m), orientation (w, x, y, z; camera x right, y down, z optical axis), fov (rad), size (px).
    """
    @staticmethod
    def looking_at(eye: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], centre: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], up: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> RetinaSpec:
        """
        A camera at `eye` looking at `centre` (m, world, shape (3,) each), with world `up` towards the top of the image.
        """
    def __init__(self) -> None:
        ...
    @property
    def height(self) -> int:
        """
        pixels; square pixels, so the vertical fov follows
        """
    @height.setter
    def height(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def horizontal_fov(self) -> float:
        """
        rad: the field of view across the image width
        """
    @horizontal_fov.setter
    def horizontal_fov(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def near(self) -> float:
        """
        m: any part of the target closer (or behind) is not seen
        """
    @near.setter
    def near(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def orientation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        """
        unit quaternion (w, x, y, z), shape (4,): the camera-to-world rotation; normalised when set
        """
    @orientation.setter
    def orientation(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: the camera centre, shape (3,)
        """
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def width(self) -> int:
        """
        pixels
        """
    @width.setter
    def width(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class RetinaFrame:
    """
    One look: image (H x W uint8 view, 255 = target), visibility, centroid (normalised x, y in [-1, 1]), depth (m).
    """
    def __init__(self) -> None:
        ...
    @property
    def centroid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        normalised (x, y) in [-1, 1], shape (2,)
        """
    @property
    def centroid_pixels(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        pixels (u, v) from the top-left corner, shape (2,)
        """
    @property
    def depth(self) -> float:
        """
        m along the optical axis to the target's centre (filled even if unseen)
        """
    @property
    def image(self) -> numpy.typing.NDArray[numpy.uint8]:
        """
        uint8, shape (height, width): 255 where the target covers a pixel centre, else 0 (a view: copy to keep)
        """
    @property
    def location(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] | None:
        """
        (x, y, z): x, y normalised, z in m; None when not seen
        """
    @property
    def pixel_count(self) -> int:
        """
        count of covered pixels
        """
    @property
    def seen(self) -> bool:
        """
        whether the whole projection is inside the image
        """
    @property
    def visibility(self) -> Visibility:
        """
        whether, and why not, the target was seen
        """
class Retina:
    """
    A pinhole camera that rasterises the target (no GPU).
    """
    def __init__(self, spec: RetinaSpec = ...) -> None:
        """
        Validates the spec (ConfigError naming the field).
        """
    def look(self, target: graspling._graspling.scene.Target, pose: graspling._graspling.physics.Pose, frame: RetinaFrame | None = None) -> RetinaFrame:
        """
        Looks at a target at a body pose; fills and returns `frame` (a copy when not given).
        """
    def look_at_body(self, target: graspling._graspling.scene.Target, states: graspling._graspling.physics.BodyStates, body: graspling._graspling.physics.BodyId) -> RetinaFrame:
        """
        Looks at a target body, its pose (and so the depth) from the world's body states.
        """
    def normalise(self, pixels: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Pixels (u, v), shape (2,), to the normalised retinal (x, y): -1 and +1 at the image's edges.
        """
    def project(self, world_point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] | None:
        """
        Where a world point (m, shape (3,)) projects: pixels (u, v) from the top-left corner, shape (2,); None when nearer than `near` or behind (it may fall outside the image).
        """
    def to_camera(self, world_point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        A world point (m, shape (3,)) in the camera frame (m).
        """
    @property
    def focal_length(self) -> float:
        """
        pixels
        """
    @property
    def spec(self) -> RetinaSpec:
        """
        the camera's description
        """
