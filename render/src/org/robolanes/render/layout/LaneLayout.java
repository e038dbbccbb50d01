package org.robolanes.render.layout;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Function;

import org.robolanes.Action;
import org.robolanes.ResourceComponent;
import org.robolanes.Sequence;
import org.robolanes.analysis.DependencyGraph;

/**
 * The lane picture of a sequence, as the editor and {@code robolanes render} both draw it: one
 * horizontal band per resource of the robot class (all of them, used or not), time flowing left to
 * right. An action's column is its dependency rank (the longest chain of predecessors before it;
 * actions on a cycle share one rank), so the picture reads like a schedule. Actions of one lane and
 * one rank are stacked. Node sizes come from the caller: measured by the browser in the editor,
 * estimated from the text for a static picture.
 */
public final class LaneLayout {

	public static final double HEADER_WIDTH = 130;
	public static final double COLUMN_GAP = 48;
	public static final double ROW_GAP = 14;
	public static final double LANE_PADDING = 16;
	public static final double EMPTY_LANE_HEIGHT = 64;
	public static final double LANE_GAP = 6;
	public static final double NEXT_COLUMN_ROOM = 120;

	public record Size(double width, double height) {
	}

	public record Box(double x, double y, double width, double height) {
		public double right() {
			return x + width;
		}

		public double centerY() {
			return y + height / 2;
		}
	}

	/** A lane: its resource (null for actions whose definition does not resolve) and its band. */
	public record Lane(ResourceComponent resource, String name, Box box, List<Action> actions) {
	}

	/** A dependency arrow from {@code from} (the predecessor) to {@code to}, through its bend points. */
	public record Arrow(Action from, Action to, List<double[]> points) {
	}

	public record Result(List<Lane> lanes, Map<Action, Box> actions, List<Arrow> arrows, double width, double height) {
	}

	private LaneLayout() {
	}

	/**
	 * Lays out a sequence below {@code top} (room the caller keeps for a header, e.g. the variables).
	 */
	public static Result layout(Sequence sequence, Function<Action, Size> sizes, double top) {
		DependencyGraph graph = new DependencyGraph(sequence);
		int[] rank = ranks(graph);
		int columns = 0;
		for (int r : rank) {
			columns = Math.max(columns, r + 1);
		}
		Map<Action, Size> size = new HashMap<>();
		double[] columnWidth = new double[columns];
		for (int i = 0; i < graph.size(); i++) {
			Size s = sizes.apply(graph.action(i));
			size.put(graph.action(i), s);
			columnWidth[rank[i]] = Math.max(columnWidth[rank[i]], s.width());
		}
		double[] columnX = new double[columns];
		double x = HEADER_WIDTH + COLUMN_GAP / 2;
		for (int c = 0; c < columns; c++) {
			columnX[c] = x;
			x += columnWidth[c] + COLUMN_GAP;
		}
		// Room right of the last column, where the editor's user drops the next action of a lane.
		double width = Math.max(x - COLUMN_GAP / 2 + NEXT_COLUMN_ROOM, HEADER_WIDTH + 320);

		Map<ResourceComponent, List<Integer>> byLane = new LinkedHashMap<>();
		if (sequence.getRobotClass() != null && !sequence.getRobotClass().eIsProxy()) {
			sequence.getRobotClass().getResources().forEach(r -> byLane.put(r, new ArrayList<>()));
		}
		List<Integer> unresolved = new ArrayList<>();
		for (int i = 0; i < graph.size(); i++) {
			ResourceComponent lane = graph.action(i).getLane();
			(lane != null && byLane.containsKey(lane) ? byLane.get(lane) : unresolved).add(i);
		}

		List<Lane> lanes = new ArrayList<>();
		Map<Action, Box> boxes = new LinkedHashMap<>();
		double y = top;
		for (Map.Entry<ResourceComponent, List<Integer>> entry : byLane.entrySet()) {
			y = placeLane(entry.getKey(), entry.getKey().getName(), entry.getValue(), graph, rank, size, columnX, y, width, lanes, boxes);
		}
		if (!unresolved.isEmpty()) {
			y = placeLane(null, "(unknown resource)", unresolved, graph, rank, size, columnX, y, width, lanes, boxes);
		}
		return new Result(List.copyOf(lanes), boxes, arrows(graph, boxes), width, y - LANE_GAP);
	}

	private static double placeLane(ResourceComponent resource, String name, List<Integer> members, DependencyGraph graph, int[] rank,
			Map<Action, Size> size, double[] columnX, double top, double width, List<Lane> lanes, Map<Action, Box> boxes) {
		Map<Integer, Double> stackHeight = new HashMap<>();
		double height = 0;
		for (int i : members) {
			Action action = graph.action(i);
			Size s = size.get(action);
			double offset = stackHeight.getOrDefault(rank[i], 0.0);
			boxes.put(action, new Box(columnX[rank[i]], top + LANE_PADDING + offset, s.width(), s.height()));
			stackHeight.put(rank[i], offset + s.height() + ROW_GAP);
			height = Math.max(height, offset + s.height());
		}
		double laneHeight = members.isEmpty() ? EMPTY_LANE_HEIGHT : height + 2 * LANE_PADDING;
		lanes.add(new Lane(resource, name, new Box(0, top, width, laneHeight), members.stream().map(graph::action).toList()));
		return top + laneHeight + LANE_GAP;
	}

	/** The longest chain of predecessors before each action, over the graph's components in topological order. */
	static int[] ranks(DependencyGraph graph) {
		int[] componentRank = new int[graph.componentCount()];
		for (int c = 0; c < graph.componentCount(); c++) {
			for (int p : graph.componentPredecessors(c)) {
				componentRank[c] = Math.max(componentRank[c], componentRank[p] + 1);
			}
		}
		int[] rank = new int[graph.size()];
		for (int i = 0; i < graph.size(); i++) {
			rank[i] = componentRank[graph.componentOf(i)];
		}
		return rank;
	}

	/** Arrows leave a node's right side and enter the successor's left side, bending half-way between. */
	private static List<Arrow> arrows(DependencyGraph graph, Map<Action, Box> boxes) {
		List<Arrow> arrows = new ArrayList<>();
		for (int s = 0; s < graph.size(); s++) {
			Action to = graph.action(s);
			Box target = boxes.get(to);
			for (int p : graph.predecessors(s)) {
				Action from = graph.action(p);
				Box source = boxes.get(from);
				List<double[]> points = new ArrayList<>();
				if (source.right() < target.x()) {
					double middle = (source.right() + target.x()) / 2;
					points.add(new double[] { source.right(), source.centerY() });
					points.add(new double[] { middle, source.centerY() });
					points.add(new double[] { middle, target.centerY() });
					points.add(new double[] { target.x(), target.centerY() });
				} else {
					// Backwards (a cycle, or a stack in one column): go around above the nodes.
					double above = Math.min(source.y(), target.y()) - ROW_GAP / 2;
					points.add(new double[] { source.right(), source.centerY() });
					points.add(new double[] { source.right() + COLUMN_GAP / 3, source.centerY() });
					points.add(new double[] { source.right() + COLUMN_GAP / 3, above });
					points.add(new double[] { target.x() - COLUMN_GAP / 3, above });
					points.add(new double[] { target.x() - COLUMN_GAP / 3, target.centerY() });
					points.add(new double[] { target.x(), target.centerY() });
				}
				arrows.add(new Arrow(from, to, points));
			}
		}
		return List.copyOf(arrows);
	}
}
