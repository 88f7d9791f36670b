"""Ring topology: doubly linked rings of nodes in flat lists. No geometry here.

A node is an index; ``point[n]`` is the id of the point it visits (several nodes may visit the
same point, which is how a ring touches itself and how bridges are built).
"""


class LinkedRings:
    """Doubly linked rings over flat lists ``point``, ``prev``, ``next``, ``alive``."""

    def __init__(self):
        self.point = []
        self.prev = []
        self.next = []
        self.alive = []

    def new_node(self, pid):
        n = len(self.point)
        self.point.append(pid)
        self.prev.append(n)
        self.next.append(n)
        self.alive.append(True)
        return n

    def add_loop(self, pids):
        """Add a closed ring visiting `pids` in order; return its first node."""
        first = len(self.point)
        count = len(pids)
        self.point.extend(pids)
        self.prev.extend(first + (k - 1) % count for k in range(count))
        self.next.extend(first + (k + 1) % count for k in range(count))
        self.alive.extend([True] * count)
        return first

    def remove(self, n):
        """Unlink node n from its ring."""
        p, q = self.prev[n], self.next[n]
        self.next[p] = q
        self.prev[q] = p
        self.alive[n] = False

    def split_in(self, r, m):
        """Join the ring through node m into the ring through node r by a two-way bridge r <-> m.

        After it, the ring runs r -> m -> ... (m's old ring) ... -> m' -> r' -> (r's old next),
        where m' and r' are new nodes visiting the same points as m and r. Returns (m', r').
        """
        r_next = self.next[r]
        m_prev = self.prev[m]
        m2 = self.new_node(self.point[m])
        r2 = self.new_node(self.point[r])
        self.next[r] = m
        self.prev[m] = r
        self.next[m_prev] = m2
        self.prev[m2] = m_prev
        self.next[m2] = r2
        self.prev[r2] = m2
        self.next[r2] = r_next
        self.prev[r_next] = r2
        return m2, r2

    def nodes_of(self, start):
        """The nodes of the ring through `start`, in order."""
        nodes = [start]
        n = self.next[start]
        while n != start:
            nodes.append(n)
            n = self.next[n]
        return nodes
