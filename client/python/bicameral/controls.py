"""Local size controls (the request's sizing.local_controls) as dataclasses.

    Vertex((100, 0, 0), size=0.5, radius=5)          a CAD vertex (corner)
    EdgePoint((50, 0, 0), size=0.5, radius=4)        a point inside a CAD edge
    FacePoint((50, 50, 0), size=1.0, radius=10.0,    a point inside a CAD face
              layers="fibonacci", layer_count=6)

`size` is s_l (> 0) and `radius` R (> 0), measured on the surface. The other
fields are optional and default to the server's defaults (proto comments of
LocalControl and README "The request"): shape "circle" | "square",
direction (x, y, z) for quads, layers "constant" | "ramp" | "sinusoidal" |
"parabolic" | "fibonacci" | "explicit" with layer_count or layer_radii, law
"parabolic" | "linear" | "geometric" (stage II), scheme "staged" |
"immediate", triangle_shape "equilateral" | "right", end_size (the size at R:
a linear size function across the chamber), ref (a face id for FacePoint,
an input node index for Vertex), transition_layers (rows of the chamber
beyond R, 0 to 10; not at vertex and edge sources in quad faces).
"""

from dataclasses import dataclass, field
from typing import Optional, Sequence, Tuple

_SHAPES = {"circle": "CHAMBER_SHAPE_CIRCLE", "square": "CHAMBER_SHAPE_SQUARE"}
_LAYERS = {"constant": "LAYER_FUNCTION_CONSTANT", "ramp": "LAYER_FUNCTION_RAMP",
           "sinusoidal": "LAYER_FUNCTION_SINUSOIDAL", "parabolic": "LAYER_FUNCTION_PARABOLIC",
           "fibonacci": "LAYER_FUNCTION_FIBONACCI", "explicit": "LAYER_FUNCTION_EXPLICIT"}
_LAWS = {"parabolic": "STAGE_TWO_LAW_PARABOLIC", "linear": "STAGE_TWO_LAW_LINEAR",
         "geometric": "STAGE_TWO_LAW_GEOMETRIC"}
_SCHEMES = {"staged": "TRANSITION_SCHEME_STAGED", "immediate": "TRANSITION_SCHEME_IMMEDIATE"}
_TRIANGLES = {"equilateral": "TRIANGLE_SHAPE_EQUILATERAL", "right": "TRIANGLE_SHAPE_RIGHT"}


def _vec3(value, name):
    try:
        x, y, z = (float(c) for c in value)
    except (TypeError, ValueError):
        raise ValueError("%s must be three numbers (x, y, z), got %r" % (name, value)) from None
    return x, y, z


def _choice(table, value, name):
    if value not in table:
        raise ValueError("%s must be one of %s, got %r" % (name, ", ".join(sorted(table)), value))
    return table[value]


@dataclass
class _Control:
    location: Tuple[float, float, float]
    size: float
    radius: float
    shape: Optional[str] = None
    direction: Optional[Tuple[float, float, float]] = None
    layers: Optional[str] = None
    layer_count: int = 0
    layer_radii: Sequence[float] = field(default_factory=tuple)
    law: Optional[str] = None
    scheme: Optional[str] = None
    triangle_shape: Optional[str] = None
    end_size: Optional[float] = None
    ref: int = 0
    transition_layers: Optional[int] = None

    KIND = "SOURCE_KIND_UNSPECIFIED"

    def to_proto(self, pb, where="controls"):
        """This control as a bicameral.v1.LocalControl; ValueError naming the argument."""
        c = pb.LocalControl(kind=pb.SourceKind.Value(self.KIND), local_size=float(self.size),
                            radius=float(self.radius), topology_ref=int(self.ref))
        x, y, z = _vec3(self.location, where + ".location")
        c.location.x, c.location.y, c.location.z = x, y, z
        if self.shape is not None:
            c.shape = pb.ChamberShape.Value(_choice(_SHAPES, self.shape, where + ".shape"))
        if self.direction is not None:
            c.direction.x, c.direction.y, c.direction.z = _vec3(self.direction, where + ".direction")
        if self.layers is not None:
            c.layers.function = pb.LayerFunction.Value(_choice(_LAYERS, self.layers, where + ".layers"))
        if self.layer_count:
            c.layers.count = int(self.layer_count)
        if len(self.layer_radii):
            c.layers.layer_radii.extend(float(r) for r in self.layer_radii)
        if self.law is not None:
            c.stage_two_law = pb.StageTwoLaw.Value(_choice(_LAWS, self.law, where + ".law"))
        if self.scheme is not None:
            c.scheme = pb.TransitionScheme.Value(_choice(_SCHEMES, self.scheme, where + ".scheme"))
        if self.triangle_shape is not None:
            c.triangle_shape = pb.TriangleShape.Value(_choice(_TRIANGLES, self.triangle_shape,
                                                              where + ".triangle_shape"))
        if self.end_size is not None:
            c.size_function.kind = pb.ChamberSizeFunction.KIND_LINEAR
            c.size_function.end_size = float(self.end_size)
        if self.transition_layers is not None:
            c.transition_layers = int(self.transition_layers)
        return c


@dataclass
class Vertex(_Control):
    """A control at a CAD vertex (the nearest one to `location`, or input node `ref`)."""
    KIND = "SOURCE_KIND_FACE_VERTEX"


@dataclass
class EdgePoint(_Control):
    """A control at the nearest point of the nearest CAD edge."""
    KIND = "SOURCE_KIND_EDGE_POINT"


@dataclass
class FacePoint(_Control):
    """A control at a point inside a CAD face (at least size / 2 from its boundary), or inside face `ref`."""
    KIND = "SOURCE_KIND_FACE_POINT"
