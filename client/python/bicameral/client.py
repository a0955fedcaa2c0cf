"""Client: one server (or several, see fan_out.py) and the calls on it."""

import json

import grpc

from . import errors, fan_out
from ._stubs import health_pb2, health_pb2_grpc, mesher_pb2_grpc, pb
from .controls import _Control
from .mesh import FaceAssembler, Mesh, message_dict

MAX_MESSAGE_BYTES = 2047 << 20  # protobuf's limit: the server's --max_message_mb bounds what it sends
_ELEMENTS = {"tri": "ELEMENT_TYPE_TRIANGLE", "triangle": "ELEMENT_TYPE_TRIANGLE", "quad": "ELEMENT_TYPE_QUAD"}


class TLS:
    """TLS settings: `ca` (PEM file of the server's CA; None: the system's roots), and for
    mutual TLS the client's `cert` and `key` (PEM files)."""

    def __init__(self, ca=None, cert=None, key=None):
        if (cert is None) != (key is None):
            raise ValueError("TLS: cert and key go together")
        self.ca, self.cert, self.key = ca, cert, key

    def credentials(self):
        def read(path):
            with open(path, "rb") as f:
                return f.read()
        return grpc.ssl_channel_credentials(root_certificates=read(self.ca) if self.ca else None,
                                            private_key=read(self.key) if self.key else None,
                                            certificate_chain=read(self.cert) if self.cert else None)


class Progress:
    """How far a call is: faces_done of faces_total, and fraction (0..1) of the meshing,
    within faces too (bicameral.v1.Progress)."""

    def __init__(self, faces_done, faces_total, fraction):
        self.faces_done, self.faces_total, self.fraction = faces_done, faces_total, fraction

    def __repr__(self):
        return "Progress(%d/%d faces, %.0f%%)" % (self.faces_done, self.faces_total, 100 * self.fraction)


def _tls_of(tls):
    if tls is None or tls is False:
        return None
    if tls is True:
        return TLS()
    if isinstance(tls, TLS):
        return tls
    return TLS(ca=str(tls))  # a CA file path


def _channel(target, tls, round_robin):
    options = [("grpc.max_receive_message_length", MAX_MESSAGE_BYTES),
               ("grpc.max_send_message_length", MAX_MESSAGE_BYTES)]
    if round_robin:
        # Every address the target resolves to (a list, a headless Service's pods).
        options.append(("grpc.service_config", json.dumps({"loadBalancingConfig": [{"round_robin": {}}]})))
    if tls is None:
        return grpc.insecure_channel(target, options=options)
    return grpc.secure_channel(target, tls.credentials(), options=options)


def build_request(surface, global_size, element, controls, beta, feature_angle, smoothing, statistics_only,
                  element_budget, request_id, sizing):
    """The bicameral.v1.MeshRequest of Client.mesh's arguments; ValueError / TypeError naming the argument."""
    if element not in _ELEMENTS:
        raise ValueError("element must be 'tri' or 'quad', got %r" % (element,))
    request = pb.MeshRequest(request_id=request_id, surface=surface.to_proto(pb))
    s = request.sizing
    s.global_size = float(global_size)
    s.element_type = pb.ElementType.Value(_ELEMENTS[element])
    if beta is not None:
        s.beta = float(beta)
    for i, c in enumerate(controls):
        if not isinstance(c, _Control):
            raise TypeError("controls[%d] must be a Vertex, EdgePoint or FacePoint, got %r" % (i, c))
        s.local_controls.append(c.to_proto(pb, "controls[%d]" % i))
    fields = pb.SizingRequest.DESCRIPTOR.fields_by_name
    for name, value in sizing.items():  # the other SizingRequest fields, by their proto names
        if name not in fields or name in ("global_size", "element_type", "beta", "local_controls"):
            raise TypeError("mesh() got an unexpected keyword argument %r (SizingRequest has %s)"
                            % (name, ", ".join(sorted(fields))))
        setattr(s, name, value)
    if feature_angle is not None:
        request.surface.feature_angle_deg = float(feature_angle)
    request.options.disable_smoothing = not smoothing
    request.options.statistics_only = bool(statistics_only)
    request.options.element_budget = int(element_budget)
    return request


class Client:
    """A connection to bicameral-server.

        Client("127.0.0.1:50051")
        Client("mesh.example.com:443", tls="ca.pem", token="...")
        Client(["10.0.0.1:50051", "10.0.0.2:50051"])           # fan-out over replicas
        Client("dns:///bicameral.ns.svc:50051", fan_out=4)      # 4 calls over what the name resolves to

    `tls`: None (plaintext), True (the system's CA roots), a CA file path, or a TLS(ca, cert, key).
    `token`: the bearer token the server's --token_file holds. `timeout`: the default call
    deadline, seconds (None: none). `round_robin`: spread calls over every address a target
    resolves to (on by itself for a fan-out). Use it as a context manager, or call close().
    """

    def __init__(self, address, tls=None, token=None, fan_out=None, timeout=None, round_robin=False):
        targets = [address] if isinstance(address, str) else list(address)
        if not targets:
            raise ValueError("address: give at least one HOST:PORT")
        self.targets = targets
        self.tls = _tls_of(tls)
        self.metadata = (("authorization", "Bearer " + token),) if token else ()
        self.timeout = timeout
        self.calls = int(fan_out) if fan_out else len(targets)
        spread = round_robin or self.calls > 1
        self._channels = [_channel(t, self.tls, round_robin=spread) for t in targets]
        self._stubs = [mesher_pb2_grpc.MesherStub(c) for c in self._channels]

    def close(self):
        for c in self._channels:
            c.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def health(self, service="", timeout=5.0):
        """grpc.health.v1 status of the (first) server: "SERVING", "NOT_SERVING", ..."""
        stub = health_pb2_grpc.HealthStub(self._channels[0])
        try:
            reply = stub.Check(health_pb2.HealthCheckRequest(service=service), timeout=timeout,
                               metadata=self.metadata)
        except grpc.RpcError as err:
            raise errors.from_rpc_error(err) from None
        return health_pb2.HealthCheckResponse.ServingStatus.Name(reply.status)

    def stats(self, timeout=5.0):
        """The (first) server's counters (bicameral.v1.ServerStats) as a dict."""
        try:
            return message_dict(self._stubs[0].GetStats(pb.StatsRequest(), timeout=timeout, metadata=self.metadata))
        except grpc.RpcError as err:
            raise errors.from_rpc_error(err) from None

    def mesh(self, surface, global_size=8.0, element="tri", controls=(), *, beta=None, feature_angle=None,
             smoothing=True, statistics_only=False, element_budget=0, request_id="", timeout=None,
             on_face=None, on_progress=None, **sizing):
        """Meshes `surface` (a Surface) and returns the Mesh.

        global_size: s_g (> 0). element: "tri" or "quad". controls: Vertex / EdgePoint / FacePoint.
        beta: H-shock bound (> 1; None: the server's 1.4). feature_angle: degrees, for surfaces
        without face ids (None: 30). smoothing: the final smoothing (protecting the chambers).
        statistics_only: no arrays come back (the Mesh has no cells). element_budget: refuse
        above this many elements (0: the server's limit). Other SizingRequest fields by their
        proto names (e.g. curvature_segments=16, small_feature_tolerance=0.5: faces narrower than
        it are meshed as one with a neighbour, each element keeping the id of the face under it).
        on_face(Face) is called as each face arrives, on_progress(Progress) as the work moves.
        timeout: seconds (None: the Client's). Ctrl-C (KeyboardInterrupt) cancels the call on
        the server and is raised again. A failed call raises a BicameralError subclass
        (InvalidArgument with .field naming the request field, FailedPrecondition, ...).
        """
        request = build_request(surface, global_size, element, controls, beta, feature_angle, smoothing,
                                statistics_only, element_budget, request_id, sizing)
        timeout = self.timeout if timeout is None else timeout
        if self.calls > 1:
            return fan_out.mesh_fan_out(self, request, timeout, on_face, on_progress)
        faces, accepted, summary = self.stream(self._stubs[0], request, timeout, on_face, on_progress)
        return Mesh(faces, message_dict(summary), message_dict(accepted))

    def stream(self, stub, request, timeout, on_face=None, on_progress=None, in_flight=None):
        """One MeshSurface call to its end: (faces, Accepted, Summary); raises BicameralError.
        in_flight: a fan_out.InFlight the call is registered with while it runs."""
        call = stub.MeshSurface(request, timeout=timeout, metadata=self.metadata)
        if in_flight is not None:
            in_flight.add(call)
        faces, accepted, summary = [], None, None
        assembler = FaceAssembler()
        try:
            for event in call:
                kind = event.WhichOneof("event")
                if kind == "accepted":
                    accepted = event.accepted
                elif kind == "face":
                    face = assembler.add(event.face, pb)
                    if face is not None:
                        faces.append(face)
                        if on_face is not None:
                            on_face(face)
                elif kind == "progress" and on_progress is not None:
                    p = event.progress
                    on_progress(Progress(p.faces_done, p.faces_total, p.fraction))
                elif kind == "summary":
                    summary = event.summary
        except grpc.RpcError as err:
            raise errors.from_rpc_error(err) from None
        except ValueError as err:
            call.cancel()
            raise errors.DataLoss("malformed reply: %s" % err) from None
        except BaseException:  # KeyboardInterrupt, or an exception from a callback
            call.cancel()
            raise
        finally:
            if in_flight is not None:
                in_flight.remove(call)
        if assembler.incomplete:
            raise errors.DataLoss("faces %s ended before their last chunk" % assembler.incomplete)
        if summary is None:
            raise errors.DataLoss("the stream ended without a summary")
        return faces, accepted, summary
