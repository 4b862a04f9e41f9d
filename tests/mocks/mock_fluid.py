#!/usr/bin/python3
"""Mock fluid partner in Python: the same physics as mock_fluid.cpp (Stokes drag in a still
fluid, F = -3 pi rho_f nu d v_s), written only from docs/protocol.md and the generated
bindings, to prove that a foreign code can take a side of the coupling."""
import math
import os
import sys
import zlib

import h5py
import numpy as np
import yaml
import zmq

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from cosim_proto import cosim_pb2 as pb  # noqa: E402

PROTOCOL_VERSION = pb.PROTOCOL_VERSION_CURRENT


def checksum(path):
    crc = 0
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            crc = zlib.crc32(block, crc)
    return "crc32:%08x" % (crc & 0xFFFFFFFF)


class Link:
    def __init__(self):
        self.timeout_ms = int(float(os.environ["COSIM_TIMEOUT_S"]) * 1000)
        self.context = zmq.Context()
        self.socket = self.context.socket(zmq.DEALER)
        self.socket.setsockopt(zmq.LINGER, 500)
        self.socket.connect(os.environ["COSIM_ENDPOINT"])
        self.sequence = 0

    def send(self, envelope):
        self.sequence += 1
        envelope.protocol_version = PROTOCOL_VERSION
        envelope.sequence = self.sequence
        self.socket.send(envelope.SerializeToString())

    def receive(self, timeout_ms):
        if not self.socket.poll(timeout_ms):
            return None
        envelope = pb.Envelope()
        envelope.ParseFromString(self.socket.recv())
        return envelope


class MockFluid:
    def __init__(self):
        self.frames = 0
        self.momentum = [0.0, 0.0, 0.0]

    def init(self, request, reply):
        scene = yaml.safe_load(request.scene_yaml)
        self.dim = int(scene["dimension"])
        fluid = scene["fluid"]
        self.density = float(fluid.get("density", 1000.0))
        self.viscosity = float(fluid.get("kinematic_viscosity", 1e-6))
        self.output_dir = request.output_dir
        forces = self.drag(request.solids)
        if not request.resuming:  # a resumed run has its t = 0 frame already
            self.write_frame(0, 0.0, request.solids, forces)
        reply.max_stable_dt = math.inf
        reply.forces.CopyFrom(forces)
        reply.active_terms.append("Stokes drag (Python)")

    def drag(self, s):
        f = pb.SolidForces(dimension=s.dimension)
        f.ids.extend(s.ids)
        for i in range(len(s.ids)):
            c = 3.0 * math.pi * self.density * self.viscosity * s.diameter[i]
            f.fx.append(-c * s.vx[i])
            f.fy.append(-c * s.vy[i])
            if self.dim == 3:
                f.fz.append(-c * s.vz[i])
        return f

    def advance(self, request, reply):
        forces = self.drag(request.solids)
        for i in range(len(forces.ids)):
            self.momentum[0] -= forces.fx[i] * request.dt
            self.momentum[1] -= forces.fy[i] * request.dt
            if self.dim == 3:
                self.momentum[2] -= forces.fz[i] * request.dt
        t_end = request.time + request.dt
        if request.write_frame:
            self.write_frame(request.step + 1, t_end, request.solids, forces)
        reply.step = request.step
        reply.time = t_end
        reply.max_stable_dt = math.inf
        reply.forces.CopyFrom(forces)
        reply.stats.add(name="momentum_x", value=self.momentum[0])
        reply.stats.add(name="momentum_y", value=self.momentum[1])

    def write_frame(self, step, time, s, f):
        n = len(s.ids)
        pos = np.zeros((n, 3))
        drag = np.zeros((n, 3))
        pos[:, 0], pos[:, 1] = s.x, s.y
        drag[:, 0], drag[:, 1] = f.fx, f.fy
        if self.dim == 3:
            pos[:, 2], drag[:, 2] = s.z, f.fz
        path = os.path.join(self.output_dir, "fluid_%06d.h5" % self.frames)
        with h5py.File(path + ".tmp", "w") as h:
            h.attrs["time"] = time
            h.attrs["step"] = np.int64(step)
            h.create_dataset("ids", data=np.array(s.ids, dtype=np.uint64))
            h.create_dataset("position", data=pos)
            h.create_dataset("fields/drag", data=drag)
        os.replace(path + ".tmp", path)
        self.frames += 1

    def checkpoint(self, request, reply):
        with h5py.File(request.path + ".tmp", "w") as h:
            h.attrs["code"] = "mock_fluid.py"
            h.attrs["frames_written"] = np.int64(self.frames)
            h.create_dataset("momentum", data=np.array(self.momentum))
        os.replace(request.path + ".tmp", request.path)
        reply.path = request.path
        reply.checksum = checksum(request.path)

    def restore(self, request, reply):
        if checksum(request.path) != request.checksum:
            raise RuntimeError("checkpoint %s does not match its checksum" % request.path)
        with h5py.File(request.path, "r") as h:
            self.momentum = list(h["momentum"][:])
            self.frames = int(h.attrs["frames_written"])
        reply.step, reply.time, reply.max_stable_dt = request.step, request.time, math.inf


def main():
    link = Link()
    hello = pb.Envelope()
    hello.hello.role = pb.ROLE_FLUID
    hello.hello.protocol_version = PROTOCOL_VERSION
    hello.hello.code_name = "mock_fluid.py"
    hello.hello.code_version = "1"
    hello.hello.session_token = os.environ["COSIM_SESSION_TOKEN"]
    link.send(hello)
    welcome = link.receive(link.timeout_ms)
    if welcome is None or not welcome.HasField("welcome"):
        print("mock_fluid.py: refused or no answer", file=sys.stderr)
        return 3
    fluid = MockFluid()
    handlers = {
        "init": ("init_reply", fluid.init),
        "advance": ("advance_reply", fluid.advance),
        "checkpoint": ("checkpoint_reply", fluid.checkpoint),
        "restore": ("restore_reply", fluid.restore),
    }
    while True:
        request = link.receive(2 * link.timeout_ms + 5000)
        if request is None:
            print("mock_fluid.py: orchestrator silent, giving up", file=sys.stderr)
            return 4
        kind = request.WhichOneof("body")
        reply = pb.Envelope()
        if kind == "shutdown":
            reply.shutdown_reply.SetInParent()
            link.send(reply)
            return 0
        if kind == "error":
            print("mock_fluid.py: run stopped: " + request.error.text, file=sys.stderr)
            return 2
        if kind not in handlers:
            reply.error.code = pb.Error.CODE_UNEXPECTED
            reply.error.text = "mock_fluid.py cannot answer " + kind
            link.send(reply)
            continue
        field, handler = handlers[kind]
        try:
            handler(getattr(request, kind), getattr(reply, field))
        except Exception as e:  # report, do not crash silently
            reply = pb.Envelope()
            reply.error.code = pb.Error.CODE_INTERNAL
            reply.error.text = "mock_fluid.py: %s" % e
            link.send(reply)
            return 2
        link.send(reply)


if __name__ == "__main__":
    sys.exit(main())
