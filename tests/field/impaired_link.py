#!/usr/bin/env python3
"""impaired_link.py IF_A IF_B LOSS DELAY_S SEED — a Wi-Fi link between two test
hosts, for a kernel without netem: every Ethernet frame that arrives on IF_A
goes out on IF_B and back, each lost with probability LOSS and sent DELAY_S
seconds late (frames keep their order). SIGUSR1 cuts the link (every frame
lost) and SIGUSR2 restores it. Runs in the namespace that holds both
interfaces; prints "link up" when it forwards."""
import heapq
import random
import signal
import socket
import sys
import threading
import time

ETH_P_ALL = 0x0003
PACKET_OUTGOING = 4


def main():
    if_a, if_b, loss, delay, seed = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])
    socks = {}
    for name in (if_a, if_b):
        s = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(ETH_P_ALL))
        s.bind((name, 0))
        socks[name] = s
    other = {if_a: if_b, if_b: if_a}
    rng = random.Random(seed)
    cut = threading.Event()
    signal.signal(signal.SIGUSR1, lambda *_: cut.set())
    signal.signal(signal.SIGUSR2, lambda *_: cut.clear())
    queue, lock, ready = [], threading.Lock(), threading.Condition(threading.Lock())
    counter = [0]

    def receive(name):
        s = socks[name]
        while True:
            frame, addr = s.recvfrom(65535)
            if addr[2] == PACKET_OUTGOING:  # what we (or the stack) sent out on it
                continue
            with lock:
                drop = cut.is_set() or rng.random() < loss
            if drop:
                continue
            with ready:
                counter[0] += 1
                heapq.heappush(queue, (time.monotonic() + delay, counter[0], other[name], frame))
                ready.notify()

    def send():
        while True:
            with ready:
                while not queue or queue[0][0] > time.monotonic():
                    ready.wait(None if not queue else max(0.0, queue[0][0] - time.monotonic()))
                _, _, name, frame = heapq.heappop(queue)
            try:
                socks[name].send(frame)
            except OSError:
                pass  # the interface went away: the test is ending

    for name in (if_a, if_b):
        threading.Thread(target=receive, args=(name,), daemon=True).start()
    threading.Thread(target=send, daemon=True).start()
    print("link up", flush=True)
    while True:
        time.sleep(3600)


if __name__ == "__main__":
    main()
