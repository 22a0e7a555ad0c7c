"""A WebSocket client in the standard library alone (RFC 6455, text frames, no extensions):
enough to read a run's stream the way the studio does, without a package CI would need."""
import base64
import json
import os
import socket
import struct


class StreamClosed(Exception):
    pass


class WsClient:
    def __init__(self, host, port, path, timeout=10.0):
        self.sock = socket.create_connection((host, port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        request = (f"GET {path} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                   f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n")
        self.sock.sendall(request.encode())
        self.buffer = b""
        while b"\r\n\r\n" not in self.buffer:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise StreamClosed("the server closed the connection during the handshake")
            self.buffer += chunk
        head, self.buffer = self.buffer.split(b"\r\n\r\n", 1)
        status = head.split(b"\r\n", 1)[0]
        if b" 101 " not in status + b" ":
            raise StreamClosed(f"no WebSocket upgrade: {status.decode(errors='replace')}")
        self.close_code = None

    def _read(self, n):
        if len(self.buffer) < n:
            parts, have = [self.buffer], len(self.buffer)
            while have < n:
                chunk = self.sock.recv(max(65536, n - have))
                if not chunk:
                    raise StreamClosed("the connection ended without a close frame")
                parts.append(chunk)
                have += len(chunk)
            self.buffer = b"".join(parts)
        out, self.buffer = self.buffer[:n], self.buffer[n:]
        return out

    def _send(self, opcode, payload=b""):
        mask = os.urandom(4)
        n = len(payload)
        header = bytes([0x80 | opcode])
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + struct.pack("!H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack("!Q", n)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(header + mask + masked)

    def message(self):
        """The next text message, or None once the server has closed the stream."""
        data = b""
        while True:
            b0, b1 = self._read(2)
            opcode, n = b0 & 0x0F, b1 & 0x7F
            if n == 126:
                n = struct.unpack("!H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack("!Q", self._read(8))[0]
            payload = self._read(n)
            if opcode == 0x8:  # close: answer it, as the protocol asks
                self.close_code = struct.unpack("!H", payload[:2])[0] if len(payload) >= 2 else None
                try:
                    self._send(0x8, payload[:2])
                except OSError:
                    pass
                self.sock.close()
                return None
            if opcode == 0x9:  # ping
                self._send(0xA, payload)
                continue
            if opcode in (0x1, 0x0):
                data += payload
                if b0 & 0x80:
                    return data.decode()

    def frames(self):
        """Every text message until the server closes the stream, unparsed."""
        out = []
        while (text := self.message()) is not None:
            out.append(text)
        return out

    def history(self):
        """Every event of the run, in order, checking the batches' `first` indices."""
        return events_of(self.frames())


def events_of(frames):
    """The events of a stream's batches, checking that each starts where the last ended."""
    events = []
    for text in frames:
        batch = json.loads(text)
        if batch.get("first") != len(events):
            raise AssertionError(f"batch starts at {batch.get('first')}, expected {len(events)}")
        events.extend(batch["messages"])
    return events
