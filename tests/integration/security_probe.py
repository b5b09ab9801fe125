"""One participant with one identity (or none), in a process of its own (Cyclone keeps one security
configuration per domain in a process), doing one thing and printing what it saw as JSON.

  security_probe.py --domain N --identity DIR|none --machine M ACTION [ARG...]
    status                 wait for M's status
    command VERB [ARG]     send one command, wait for its reply
    bad-input              control characters, stale, replayed and oversized commands
    flood PROGRAM          run PROGRAM, send 10,000 commands in about a second, abort, and measure
    run PROGRAM            load, start, wait for done

The identity goes in through the standard dds.sec.* participant properties, with Cyclone's own
plugins (not nurbsd's access-control shim): an independent client.
"""
import argparse
import json
import random
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import cyclonedds.idl.annotations as annotate
from cyclonedds.core import Policy, Qos
from cyclonedds.idl import IdlStruct
from cyclonedds.pub import DataWriter, Publisher
from cyclonedds.topic import Topic

from nurbsd_dds import COMMAND_TOPIC, Client, Command


@dataclass
@annotate.final
class UnboundedCommand(IdlStruct, typename="nurbsd::v2::Command"):
    """The v2 command as a careless or hostile peer writes it: strings without their bounds."""
    machine: str
    annotate.key("machine")
    id: int = 0
    verb: str = ""
    argument: str = ""
    client: str = ""
    lifetime_ms: int = 0


def security_qos(folder):
    folder = Path(folder).resolve()
    uri = lambda name: f"file:{folder / name}"
    return Qos(
        Policy.Property("dds.sec.auth.library.path", "dds_security_auth"),
        Policy.Property("dds.sec.auth.library.init", "init_authentication"),
        Policy.Property("dds.sec.auth.library.finalize", "finalize_authentication"),
        Policy.Property("dds.sec.auth.identity_ca", uri("identity_ca.pem")),
        Policy.Property("dds.sec.auth.identity_certificate", uri("identity.pem")),
        Policy.Property("dds.sec.auth.private_key", uri("identity.key")),
        Policy.Property("dds.sec.crypto.library.path", "dds_security_crypto"),
        Policy.Property("dds.sec.crypto.library.init", "init_crypto"),
        Policy.Property("dds.sec.crypto.library.finalize", "finalize_crypto"),
        Policy.Property("dds.sec.access.library.path", "dds_security_ac"),
        Policy.Property("dds.sec.access.library.init", "init_access_control"),
        Policy.Property("dds.sec.access.library.finalize", "finalize_access_control"),
        Policy.Property("dds.sec.access.permissions_ca", uri("permissions_ca.pem")),
        Policy.Property("dds.sec.access.governance", uri("governance.p7s")),
        Policy.Property("dds.sec.access.permissions", uri("permissions.p7s")))


def wait_reply(client, command_id, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        client.poll()
        got = client.replies_to(command_id)
        if got:
            return got[0]
        time.sleep(0.005)
    return None


def as_dict(reply):
    return None if reply is None else {"accepted": reply.accepted, "message": reply.message, "sender": reply.sender}


def wait_status(client, machine, timeout, states=None):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        client.poll()
        s = client.latest.get(machine)
        if s is not None and (states is None or s.state in states):
            return s
        time.sleep(0.005)
    return None


def rss_kb(pid):
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--domain", type=int, required=True)
    ap.add_argument("--identity", required=True)
    ap.add_argument("--machine", required=True)
    ap.add_argument("--timeout", type=float, default=5.0)
    ap.add_argument("--status-only", action="store_true", help="no command or reply topic (an observer)")
    ap.add_argument("--daemon-pid", type=int, help="flood: whose memory to watch")
    ap.add_argument("action")
    ap.add_argument("args", nargs="*")
    a = ap.parse_args()
    out = {}
    try:
        qos = None if a.identity == "none" else security_qos(a.identity)
        client = Client(a.domain, name="probe", machines=(a.machine,), qos=qos, commands=not a.status_only)
    except Exception as e:  # the middleware refused this participant or its endpoints
        print(json.dumps({"refused": str(e)}))
        return
    status = wait_status(client, a.machine, a.timeout)
    out["status"] = None if status is None else status.state
    try:
        if a.action == "status":
            pass
        elif a.action == "command":
            verb, argument = a.args[0], (a.args[1] if len(a.args) > 1 else "")
            out["reply"] = as_dict(wait_reply(client, client.send(a.machine, verb, argument), a.timeout))
            time.sleep(0.3)
            s = wait_status(client, a.machine, 1.0)
            out["status_after"] = None if s is None else s.state
        elif a.action == "bad-input":
            out.update(bad_input(client, a.machine, a.timeout))
        elif a.action == "run":
            out.update(run(client, a.machine, a.args[0], a.timeout))
        elif a.action == "flood":
            out.update(flood(client, a.machine, a.args[0], a.daemon_pid, a.timeout))
    except Exception as e:
        out["error"] = f"{type(e).__name__}: {e}"
    print(json.dumps(out))


def bad_input(client, machine, timeout):
    out = {}
    out["control"] = as_dict(wait_reply(client, client.send(machine, "load", "x.ngc\n<3>FAKE"), timeout))
    stale_ns = time.time_ns() - 60 * 10**9
    out["stale"] = as_dict(wait_reply(client, client.send(machine, "load", "square.ngc", timestamp=stale_ns), timeout))
    # A replay: the same id again, as a recorded sample would come back.
    first = client.send(machine, "override", "1.0")
    wait_reply(client, first, timeout)
    client.send(machine, "override", "1.0", command_id=first)
    time.sleep(1.0)
    client.poll()
    out["replay_replies"] = len(client.replies_to(first))
    # Oversized: written with a type that does not bound its strings.
    topic = Topic(client.participant, COMMAND_TOPIC, UnboundedCommand)
    writer = DataWriter(Publisher(client.participant, qos=Qos(Policy.Partition([machine]))), topic,
                        qos=Qos(client.reliable, Policy.Durability.Volatile, Policy.History.KeepAll))
    big = random.getrandbits(63)
    try:
        writer.write(UnboundedCommand(machine=machine, id=big, verb="load", argument="a" * 100000, client="big",
                                      lifetime_ms=5000))
        out["oversized_written"] = True
    except Exception as e:
        out["oversized_written"] = f"refused: {e}"
    time.sleep(1.0)
    client.poll()
    out["oversized_replies"] = len(client.replies_to(big))
    out["after"] = as_dict(wait_reply(client, client.send(machine, "override", "1.0"), timeout))
    return out


def run(client, machine, program, timeout):
    out = {"load": as_dict(wait_reply(client, client.send(machine, "load", program), timeout))}
    out["start"] = as_dict(wait_reply(client, client.send(machine, "start"), timeout))
    end = wait_status(client, machine, 120.0, {"done", "aborted", "fault"})
    out["end"] = None if end is None else end.state
    if end is not None:
        out["overruns"] = end.overruns
        out["cycles"] = end.cycles
    return out


def flood(client, machine, program, daemon_pid, timeout):
    out = {"load": as_dict(wait_reply(client, client.send(machine, "load", program), timeout)),
           "start": as_dict(wait_reply(client, client.send(machine, "start"), timeout))}
    running = wait_status(client, machine, timeout, {"running"})
    out["overruns_before"] = running.overruns if running else None
    out["rss_kb_before"] = rss_kb(daemon_pid) if daemon_pid else None
    # The abort goes through a writer of its own, as a pendant's stop button would.
    abort_writer = DataWriter(Publisher(client.participant, qos=Qos(Policy.Partition([machine]))), client.command_topic,
                              qos=Qos(client.reliable, Policy.Durability.Volatile, Policy.History.KeepAll))
    flood_ids = []
    started = time.monotonic()
    while len(flood_ids) < 10000 and time.monotonic() - started < 1.5:
        command_id = random.getrandbits(64)
        try:
            client.writer(machine).write(Command(machine=machine, id=command_id, verb="override", argument="1.0",
                                                 client="flood", lifetime_ms=5000))
            flood_ids.append(command_id)
        except Exception:
            pass  # the reader is full and the writer waited its max blocking time: not sent
    out["flood_written"] = len(flood_ids)
    out["flood_seconds"] = round(time.monotonic() - started, 3)
    out["rss_kb_during"] = rss_kb(daemon_pid) if daemon_pid else None
    abort_id = random.getrandbits(64)
    sent = time.monotonic()
    abort_writer.write(Command(machine=machine, id=abort_id, verb="abort", argument="", client="stop-button",
                               lifetime_ms=5000))
    reply = None
    while time.monotonic() - sent < timeout and reply is None:
        client.poll()
        got = client.replies_to(abort_id)
        reply = got[0] if got else None
    out["abort_reply_ms"] = round(1000 * (time.monotonic() - sent), 1) if reply else None
    out["abort"] = as_dict(reply)
    ended = wait_status(client, machine, timeout, {"aborted", "done"})
    out["abort_state_ms"] = round(1000 * (time.monotonic() - sent), 1) if ended else None
    out["end"] = None if ended is None else ended.state
    out["overruns_after"] = ended.overruns if ended else None
    wanted = set(flood_ids)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        client.poll()
        if wanted <= {r.id for r in client.reply_log}:
            break
        time.sleep(0.05)
    counts = {}
    for r in client.reply_log:
        counts[r.id] = counts.get(r.id, 0) + 1
    out["flood_answered"] = sum(1 for i in flood_ids if counts.get(i, 0) >= 1)
    out["flood_answered_twice"] = sum(1 for i in flood_ids if counts.get(i, 0) > 1)
    out["flood_accepted"] = sum(1 for r in client.reply_log if r.id in wanted and r.accepted)
    out["flood_rate_limited"] = sum(1 for r in client.reply_log if "rate limit" in r.message)
    out["rss_kb_after"] = rss_kb(daemon_pid) if daemon_pid else None
    return out


if __name__ == "__main__":
    sys.exit(main())
