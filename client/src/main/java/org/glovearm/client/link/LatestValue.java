// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;

/**
 * A one-slot mailbox where the newest value replaces an unread one: the capture loop never waits
 * for a slow link, and the link always sends the freshest command.
 */
public final class LatestValue<T> {
    private final ReentrantLock lock = new ReentrantLock();
    private final Condition filled = lock.newCondition();
    private T value;

    /** Stores {@code v}; returns true when it replaced a value nobody had taken. */
    public boolean put(T v) {
        lock.lock();
        try {
            boolean replaced = value != null;
            value = v;
            filled.signal();
            return replaced;
        } finally {
            lock.unlock();
        }
    }

    /**
     * Stores {@code v} only when the slot is empty (a resend must not replace a newer command);
     * returns whether it did.
     */
    public boolean putIfEmpty(T v) {
        lock.lock();
        try {
            if (value != null) {
                return false;
            }
            value = v;
            filled.signal();
            return true;
        } finally {
            lock.unlock();
        }
    }

    /** Drops the waiting value, if any; true when there was one. */
    public boolean clear() {
        lock.lock();
        try {
            boolean had = value != null;
            value = null;
            return had;
        } finally {
            lock.unlock();
        }
    }

    /** True when no value waits to be taken. */
    public boolean isEmpty() {
        lock.lock();
        try {
            return value == null;
        } finally {
            lock.unlock();
        }
    }

    /** Takes the value, waiting at most {@code timeoutMs}; null when none came. */
    public T take(long timeoutMs) throws InterruptedException {
        lock.lock();
        try {
            long remainingNs = TimeUnit.MILLISECONDS.toNanos(timeoutMs);
            while (value == null && remainingNs > 0) {
                remainingNs = filled.awaitNanos(remainingNs);
            }
            T v = value;
            value = null;
            return v;
        } finally {
            lock.unlock();
        }
    }
}
