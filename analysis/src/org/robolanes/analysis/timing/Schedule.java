package org.robolanes.analysis.timing;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.stream.IntStream;

import org.robolanes.Action;

/**
 * When each action of one iteration ran, as {@link Timeline} simulated it, and what follows from
 * that: the makespan, the critical path, each action's slack and each resource's utilisation.
 * Times are seconds from the start of the iteration.
 */
public final class Schedule {

	/** One link of the critical path: an action, and what it waited for before it could start. */
	public record Step(Action action, double start, double finish, Action waitedFor, boolean forResource) {
	}

	private final Timeline timeline;
	private final double[] duration;
	private final double[] start;
	private final double[] finish;
	private final int[] cause;
	private final boolean[] waitedForResource;
	/** Starts ({@code 2a}) and finishes ({@code 2a + 1}) in the order they happened. */
	private final int[] events;
	private final double makespan;

	Schedule(Timeline timeline, double[] duration, double[] start, double[] finish, int[] cause, boolean[] waitedForResource, int[] events) {
		this.timeline = timeline;
		this.duration = duration;
		this.start = start;
		this.finish = finish;
		this.cause = cause;
		this.waitedForResource = waitedForResource;
		this.events = events;
		this.makespan = IntStream.range(0, finish.length).mapToDouble(i -> finish[i]).max().orElse(0);
	}

	public double makespan() {
		return makespan;
	}

	public int size() {
		return start.length;
	}

	public Action action(int i) {
		return timeline.graph().action(i);
	}

	public double start(int i) {
		return start[i];
	}

	public double finish(int i) {
		return finish[i];
	}

	public double duration(int i) {
		return duration[i];
	}

	/**
	 * The chain that set the makespan, first to last: from the action that finished last, back
	 * through whatever each one waited for — its last predecessor, or its resource (and so the action
	 * that ran there before it) — to an action that started at once.
	 */
	public List<Step> criticalPath() {
		List<Step> path = new ArrayList<>();
		int last = -1;
		for (int i = 0; i < finish.length; i++) {
			if (last < 0 || finish[i] > finish[last]) {
				last = i;
			}
		}
		for (int a = last; a >= 0; a = cause[a]) {
			path.add(new Step(action(a), start[a], finish[a], cause[a] < 0 ? null : action(cause[a]), waitedForResource[a]));
		}
		Collections.reverse(path);
		return path;
	}

	/**
	 * By action index: how much later it could have started without making the iteration longer,
	 * keeping the order in which each resource ran its actions.
	 */
	public double[] slack() {
		int n = start.length;
		int[] nextOnLane = nextOnLane();
		double[] latestStart = new double[n];
		int[] order = scheduleOrder(nextOnLane);
		for (int k = n - 1; k >= 0; k--) {
			int a = order[k];
			double latestFinish = makespan;
			for (int s : timeline.graph().successors(a)) {
				latestFinish = Math.min(latestFinish, latestStart[s]);
			}
			if (nextOnLane[a] >= 0) {
				latestFinish = Math.min(latestFinish, latestStart[nextOnLane[a]]);
			}
			latestStart[a] = latestFinish - duration[a];
		}
		double[] slack = new double[n];
		for (int i = 0; i < n; i++) {
			slack[i] = Math.max(0, latestStart[i] - start[i]);
		}
		return slack;
	}

	/** The actions in an order that respects both the dependencies and each resource's order (Kahn's algorithm). */
	private int[] scheduleOrder(int[] nextOnLane) {
		int n = start.length;
		int[] incoming = new int[n];
		for (int a = 0; a < n; a++) {
			for (int s : timeline.graph().successors(a)) {
				incoming[s]++;
			}
			if (nextOnLane[a] >= 0) {
				incoming[nextOnLane[a]]++;
			}
		}
		int[] order = new int[n];
		int head = 0;
		int tail = 0;
		for (int a = 0; a < n; a++) {
			if (incoming[a] == 0) {
				order[tail++] = a;
			}
		}
		while (head < tail) {
			int a = order[head++];
			for (int s : timeline.graph().successors(a)) {
				if (--incoming[s] == 0) {
					order[tail++] = s;
				}
			}
			if (nextOnLane[a] >= 0 && --incoming[nextOnLane[a]] == 0) {
				order[tail++] = nextOnLane[a];
			}
		}
		return order;
	}

	/** By action index: the action its resource ran next, or -1. */
	private int[] nextOnLane() {
		int[] next = new int[start.length];
		Arrays.fill(next, -1);
		int[] previous = new int[timeline.lanes().size()];
		Arrays.fill(previous, -1);
		for (int event : events) {
			if (event % 2 == 1) {
				continue;
			}
			int a = event / 2;
			int lane = timeline.laneOf(a);
			if (previous[lane] >= 0) {
				next[previous[lane]] = a;
			}
			previous[lane] = a;
		}
		return next;
	}

	/**
	 * The starts ({@code 2a}) and finishes ({@code 2a + 1}) of the actions in the order they happened
	 * (at one instant, in the order the simulation took them): the run log of this schedule.
	 */
	public int[] events() {
		return events.clone();
	}

	/** By lane index (see {@link Timeline#lanes()}): the share of the makespan its resource was busy. */
	public double[] utilisation() {
		double[] busy = new double[timeline.lanes().size()];
		for (int i = 0; i < start.length; i++) {
			busy[timeline.laneOf(i)] += duration[i];
		}
		for (int l = 0; l < busy.length; l++) {
			busy[l] = makespan == 0 ? 0 : busy[l] / makespan;
		}
		return busy;
	}

	public Timeline timeline() {
		return timeline;
	}
}
