import os
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

class Error(Exception): ...
class InputError(Error, ValueError): ...
class LimitError(Error, RuntimeError): ...
class OutputError(Error, OSError): ...
class Cancelled(Exception): ...

class Shape:
    name: str
    label: Optional[int]
    role: str
    parent: Optional[int]
    colour: Optional[tuple[int, int, int]]
    first_frame: int
    last_frame: int
    curve: str
    vertex_count: int
    key_frames: npt.NDArray[np.int32]
    keys: npt.NDArray[np.float64]
    tangents: Optional[tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]]
    corners: Optional[npt.NDArray[np.bool_]]
    transform: Optional[dict[str, Any]]
    def points(self, frame: float) -> npt.NDArray[np.float64]: ...
    def outline(self, frame: float) -> npt.NDArray[np.float64]: ...

class Result:
    shapes: list[Shape]
    metrics: dict[str, Any]
    stage_seconds: dict[str, float]
    load_seconds: float
    warnings: list[str]
    width: int
    height: int
    first_frame: int
    last_frame: int
    source_first_frame: int
    fps: float
    params: dict[str, float]
    def to_json(self) -> str: ...
    def write(self, path: Union[str, os.PathLike[str]], format: Optional[str] = None, *,
              nuke_set_project: bool = False, fxs_session_start: Optional[int] = None) -> None: ...

def trace(masks: Union[npt.ArrayLike, Sequence[npt.ArrayLike], str, os.PathLike[str]], *,
          progress: Optional[Callable[[str, float], Optional[bool]]] = None, **params: Any) -> Result: ...
def load_masks(path: Union[str, os.PathLike[str]], **options: Any) -> npt.NDArray[np.bool_]: ...
def formats() -> list[dict[str, Any]]: ...
def parameters() -> list[dict[str, Any]]: ...
def keyword_names() -> list[str]: ...
