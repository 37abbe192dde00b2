"""Nothing lost: tfd-designer killed (SIGKILL) in the middle of a scripted session leaves a
whole journal of the actions it completed, and the next start recovers exactly those.

    python3 recover_after_kill.py --designer BIN --journal SESSION.json --work DIR
"""

import argparse
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--designer", required=True)
    parser.add_argument("--journal", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    sessions = os.path.join(args.work, "sessions")
    os.makedirs(sessions)
    with open(args.journal) as f:
        script = json.load(f)["actions"]

    # 1. A session performing one action every 150 ms, killed once a few are done.
    app = subprocess.Popen([args.designer, "--replay", args.journal, "--replay-delay", "150",
                            "--session-dir", sessions],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    journal = os.path.join(sessions, "session-%d.json" % app.pid)
    done = 0
    deadline = time.time() + 60
    while time.time() < deadline and done < 6:
        time.sleep(0.02)
        try:
            with open(journal) as f:
                done = len(json.load(f)["actions"])  # always a whole file: written atomically
        except FileNotFoundError:
            pass
    app.send_signal(signal.SIGKILL)
    app.wait()
    with open(journal) as f:
        left = json.load(f)["actions"]
    print("killed after %d of %d actions" % (len(left), len(script)))
    if not 6 <= len(left) < len(script):
        print("FAIL: the kill should come in the middle of the session")
        return 1
    if left != script[:len(left)]:
        print("FAIL: the journal on disk is not the actions performed, in order")
        return 1

    # 2. The next start recovers them: the same design as replaying exactly those actions.
    recovered = os.path.join(args.work, "recovered.json")
    run = subprocess.run([args.designer, "--recover", "--save", recovered, "--quit",
                          "--session-dir", sessions], capture_output=True, text=True, timeout=120)
    print(run.stdout + run.stderr)
    if run.returncode != 0 or "recovered %d actions" % len(left) not in run.stderr:
        print("FAIL: recovery exited with %d" % run.returncode)
        return 1
    prefix = os.path.join(args.work, "prefix.json")
    with open(prefix, "w") as f:
        json.dump({"format": "tfd-session", "version": 1, "actions": left}, f)
    expected = os.path.join(args.work, "expected.json")
    run = subprocess.run([args.designer, "--replay", prefix, "--save", expected, "--quit",
                          "--no-recover", "--session-dir", os.path.join(args.work, "other")],
                         capture_output=True, text=True, timeout=120)
    if run.returncode != 0:
        print(run.stdout + run.stderr)
        return 1
    with open(recovered, "rb") as a, open(expected, "rb") as b:
        if a.read() != b.read():
            print("FAIL: the recovered design is not the design of the completed actions")
            return 1
    # 3. Offered once: the journal is set aside, and a closed session leaves none behind.
    if glob.glob(os.path.join(sessions, "session-*.json")):
        print("FAIL: journals left to recover: %s" % glob.glob(os.path.join(sessions, "*")))
        return 1
    if not os.path.exists(journal[:-5] + ".recovered"):
        print("FAIL: the recovered journal was not kept aside")
        return 1
    print("recovered the %d completed actions exactly" % len(left))
    return 0


if __name__ == "__main__":
    sys.exit(main())
