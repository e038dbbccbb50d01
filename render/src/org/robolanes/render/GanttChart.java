package org.robolanes.render;

import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

import org.robolanes.Action;
import org.robolanes.ResourceComponent;
import org.robolanes.analysis.timing.Schedule;
import org.robolanes.analysis.timing.TimeRange;
import org.robolanes.analysis.timing.TimingAnalysis;
import org.robolanes.edit.Labels;
import org.robolanes.render.layout.LaneLayout;
import org.robolanes.render.layout.TextMetrics;

/**
 * The nominal schedule as a Gantt chart: one row per resource (the lanes, in the robot class's
 * order), one bar per action of each iteration, arrows for the dependencies, the critical path in
 * red. As SVG, or as a self-contained HTML page whose bars tell their details on hover.
 */
public final class GanttChart {

	private static final double ROW = 34;
	private static final double BAR = 22;
	private static final double TOP = 56;
	private static final double RIGHT_MARGIN = 40;

	private GanttChart() {
	}

	public static String svg(TimingAnalysis.Result result, String title) {
		Schedule schedule = result.nominal();
		List<ResourceComponent> rows = rows(result);
		double total = Math.max(result.makespan(), 1e-9);
		double width = Math.max(720, Math.min(4000, 120 * Math.max(1, schedule.size() / Math.max(1, rows.size()))));
		double scale = (width - LaneLayout.HEADER_WIDTH - RIGHT_MARGIN) / total;
		double height = TOP + rows.size() * ROW + 40;
		Set<Action> critical = new HashSet<>();
		schedule.criticalPath().forEach(step -> critical.add(step.action()));
		StringBuilder svg = new StringBuilder();
		svg.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\""
				+ " font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">%n", width, height, width, height));
		svg.append("  <title>").append(LaneSvg.escape(title)).append("</title>\n");
		svg.append("  <defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" orient=\"auto\">"
				+ "<path d=\"M0,0 L10,5 L0,10 z\" fill=\"#5d6b7a\"/></marker></defs>\n");
		svg.append("  <rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n");
		svg.append(text(10, 22, title, "font-size=\"15\" font-weight=\"bold\" fill=\"#1f2d3d\""));
		for (int r = 0; r < rows.size(); r++) {
			double y = TOP + r * ROW;
			svg.append(String.format(Locale.ROOT, "  <rect x=\"0\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"/>%n", y, width, ROW,
					r % 2 == 0 ? "#f4f7fb" : "#ffffff"));
			svg.append(text(10, y + ROW / 2 + 4, rows.get(r).getName(), "font-weight=\"bold\" fill=\"#1f2d3d\""));
		}
		axis(svg, total, scale, height);
		double[] slack = schedule.slack();
		for (int k = 0; k < result.iterations(); k++) {
			double offset = k * schedule.makespan();
			for (int a = 0; a < schedule.size(); a++) {
				for (Action predecessor : schedule.action(a).getAfter()) {
					int p = indexOf(schedule, predecessor);
					double x1 = x(offset + schedule.finish(p), scale);
					double y1 = rowY(rows, schedule.action(p)) + ROW / 2;
					double x2 = x(offset + schedule.start(a), scale);
					double y2 = rowY(rows, schedule.action(a)) + ROW / 2;
					boolean onPath = critical.contains(schedule.action(a)) && critical.contains(predecessor);
					svg.append(String.format(Locale.ROOT, "  <path class=\"dependency\" d=\"M%.1f,%.1f C%.1f,%.1f %.1f,%.1f %.1f,%.1f\" fill=\"none\""
							+ " stroke=\"%s\" stroke-width=\"%s\" marker-end=\"url(#arrow)\"/>%n", x1, y1, x1 + 12, y1, x2 - 12, y2, x2, y2,
							onPath ? "#c62828" : "#8a97a5", onPath ? "1.8" : "1"));
				}
			}
			for (int a = 0; a < schedule.size(); a++) {
				bar(svg, result, slack[a], a, k, offset, scale, rows, critical.contains(schedule.action(a)));
			}
		}
		return svg.append("</svg>\n").toString();
	}

	public static String html(TimingAnalysis.Result result, String title) {
		return """
				<!DOCTYPE html>
				<html lang="en"><head><meta charset="utf-8"><title>%1$s</title>
				<style>
				body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 16px; color: #1f2d3d; }
				#details { position: fixed; pointer-events: none; display: none; background: #fff; border: 1px solid #9ab6dd;
				  border-radius: 4px; padding: 6px 10px; font-size: 13px; white-space: pre; box-shadow: 0 2px 6px rgba(0,0,0,.15); }
				g.bar { cursor: default; } g.bar:hover rect { stroke-width: 2.5; }
				</style></head><body>
				%2$s
				<div id="details"></div>
				<script>
				const details = document.getElementById('details');
				for (const bar of document.querySelectorAll('g.bar')) {
				  bar.addEventListener('mousemove', e => { details.textContent = bar.dataset.details; details.style.display = 'block';
				    details.style.left = (e.clientX + 14) + 'px'; details.style.top = (e.clientY + 14) + 'px'; });
				  bar.addEventListener('mouseleave', () => details.style.display = 'none');
				}
				</script>
				</body></html>
				""".formatted(LaneSvg.escape(title), svg(result, title));
	}

	private static void bar(StringBuilder svg, TimingAnalysis.Result result, double slack, int a, int iteration, double offset, double scale,
			List<ResourceComponent> rows, boolean critical) {
		Schedule schedule = result.nominal();
		Action action = schedule.action(a);
		double x = x(offset + schedule.start(a), scale);
		double w = Math.max(1.5, schedule.duration(a) * scale);
		double y = rowY(rows, action) + (ROW - BAR) / 2;
		TimeRange range = result.ranges()[a];
		String details = action.getName() + (result.iterations() > 1 ? " (iteration " + (iteration + 1) + ")" : "") + "\n" + Labels.call(action)
				+ "\n" + seconds(offset + schedule.start(a)) + " to " + seconds(offset + schedule.finish(a)) + ", takes " + seconds(schedule.duration(a))
				+ (range.isFixed() ? "" : " (" + seconds(range.minimum()) + " to " + seconds(range.maximum()) + ")")
				+ (range.defaulted() ? " (default: no duration declared)" : "") + "\nslack " + seconds(slack)
				+ (critical ? "\non the critical path" : "");
		svg.append(String.format(Locale.ROOT, "  <g class=\"bar%s\" data-details=\"%s\"><title>%s</title>"
				+ "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" rx=\"4\" fill=\"%s\" stroke=\"%s\" stroke-width=\"%s\"%s/>", critical ? " critical" : "",
				LaneSvg.escape(details).replace("\n", "&#10;"), LaneSvg.escape(details), x, y, w, BAR, critical ? "#fde2e2" : "#e8f0fb", critical ? "#c62828" : "#4a78b0",
				critical ? "2" : "1.2", range.defaulted() ? " stroke-dasharray=\"4 3\"" : ""));
		if (TextMetrics.width(action.getName(), 11, false) + 8 < w) {
			svg.append(text(x + 4, y + BAR / 2 + 4, action.getName(), "font-size=\"11\" fill=\"#1f2d3d\"").stripTrailing());
		}
		svg.append("</g>\n");
	}

	private static void axis(StringBuilder svg, double total, double scale, double height) {
		double step = niceStep(total / 8);
		for (double t = 0; t <= total + step / 2; t += step) {
			double x = x(t, scale);
			svg.append(String.format(Locale.ROOT, "  <line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#dde3ea\"/>%n", x, TOP - 6, x, height - 30));
			svg.append(text(x - 8, height - 14, seconds(t), "font-size=\"11\" fill=\"#5d6b7a\""));
		}
	}

	/** 1, 2 or 5 times a power of ten. */
	static double niceStep(double rough) {
		double power = Math.pow(10, Math.floor(Math.log10(Math.max(rough, 1e-9))));
		for (double factor : new double[] { 1, 2, 5, 10 }) {
			if (factor * power >= rough) {
				return factor * power;
			}
		}
		return 10 * power;
	}

	/** The rows: the robot class's resources that the sequence uses, in the robot class's order. */
	private static List<ResourceComponent> rows(TimingAnalysis.Result result) {
		List<ResourceComponent> used = result.timeline().lanes();
		ResourceComponent any = used.isEmpty() ? null : used.get(0);
		if (any == null || any.getRobotClass() == null) {
			return used;
		}
		return any.getRobotClass().getResources().stream().filter(used::contains).toList();
	}

	private static double rowY(List<ResourceComponent> rows, Action action) {
		return TOP + rows.indexOf(action.getLane()) * ROW;
	}

	private static int indexOf(Schedule schedule, Action action) {
		return schedule.timeline().graph().indexOf(action);
	}

	private static double x(double time, double scale) {
		return LaneLayout.HEADER_WIDTH + time * scale;
	}

	/** {@code 2 s}, {@code 0.035 s}: seconds to the millisecond, the finest unit a duration is written in. */
	public static String seconds(double value) {
		return Labels.decimal(Math.round(value * 1e3) / 1e3) + " s";
	}

	private static String text(double x, double y, String content, String attributes) {
		return String.format(Locale.ROOT, "  <text x=\"%.1f\" y=\"%.1f\" %s>%s</text>%n", x, y, attributes, LaneSvg.escape(content));
	}
}
