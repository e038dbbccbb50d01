/** @jsx svg */
import {
    Bounds,
    GEdge,
    GEdgeView,
    GGraph,
    GGraphView,
    GNode,
    Point,
    RenderingContext,
    ShapeView,
    angleOfPoint,
    getAbsoluteBounds,
    getAbsoluteRouteBounds,
    svg,
    toDegrees
} from '@eclipse-glsp/client';
import { injectable } from 'inversify';
import { VNode } from 'snabbdom';

const HEADER_WIDTH = 130;

/**
 * The diagram. Sprotty's graph view routes every edge of the model up front, to find where edges
 * cross, which these edge views do not draw; on a large diagram that was most of the time an edit
 * took to show. Here each arrow on screen routes itself.
 */
@injectable()
export class LanesGraphView extends GGraphView {
    override render(graph: Readonly<GGraph>, context: RenderingContext): VNode {
        const transform = `scale(${graph.zoom}) translate(${-graph.scroll.x},${-graph.scroll.y})`;
        const view = (
            <svg class-sprotty-graph={true}>
                <g transform={transform}>{context.renderChildren(graph)}</g>
            </svg>
        );
        view.data = { ...view.data, style: { ...view.data?.style, ...this.getGridStyle(graph, context) } };
        return view;
    }
}

/**
 * A dependency: a polyline with an arrow head where it enters the later action. An arrow whose
 * ends and bends all lie off screen is not drawn at all (GLSP's edge view would route and draw it).
 */
@injectable()
export class DependencyEdgeView extends GEdgeView {
    override render(edge: Readonly<GEdge>, context: RenderingContext): VNode {
        // Sprotty's renderer leaves out an element whose view returns nothing (its own edge view does so off screen).
        return this.mayBeOnScreen(edge, context) ? super.render(edge, context) : (undefined as unknown as VNode);
    }

    /** Whether the box around both ends and every bend meets the viewport: cheap, and never wrong for a straight or bent arrow. */
    protected mayBeOnScreen(edge: Readonly<GEdge>, context: RenderingContext): boolean {
        const source = edge.source;
        const target = edge.target;
        if (context.targetKind === 'hidden' || source === undefined || target === undefined) {
            return true;
        }
        let box = Bounds.combine(getAbsoluteBounds(source), getAbsoluteBounds(target));
        if (edge.routingPoints.length > 0) {
            box = Bounds.combine(box, getAbsoluteRouteBounds(edge, edge.routingPoints));
        }
        const canvas = edge.root.canvasBounds;
        return box.x <= canvas.width && box.x + box.width >= 0 && box.y <= canvas.height && box.y + box.height >= 0;
    }

    protected override renderAdditionals(edge: GEdge, segments: Point[], context: RenderingContext): VNode[] {
        const additionals = super.renderAdditionals(edge, segments, context);
        const before = segments[segments.length - 2];
        const end = segments[segments.length - 1];
        additionals.push(
            <path
                class-sprotty-edge={true}
                class-arrow={true}
                d='M 1,0 L 11,-5 L 11,5 Z'
                transform={`rotate(${toDegrees(angleOfPoint(Point.subtract(before, end)))} ${end.x} ${end.y}) translate(${end.x} ${end.y})`}
            />
        );
        return additionals;
    }
}

/** A lane: a light band for one resource, with the resource's name in a header column on the left. */
@injectable()
export class LaneView extends ShapeView {
    render(lane: Readonly<GNode>, context: RenderingContext): VNode | undefined {
        if (!this.isVisible(lane, context)) {
            return undefined;
        }
        const name = String((lane as unknown as { args?: Record<string, unknown> }).args?.['name'] ?? '');
        return (
            <g class-lane={true}>
                <rect class-lane-band={true} x={0} y={0} width={Math.max(0, lane.size.width)} height={Math.max(0, lane.size.height)} />
                <rect class-lane-header={true} x={0} y={0} width={HEADER_WIDTH} height={Math.max(0, lane.size.height)} />
                <text class-lane-name={true} x={10} y={20}>{name}</text>
                {context.renderChildren(lane)}
            </g>
        );
    }
}

/** The variables panel above the lanes. */
@injectable()
export class VariablesView extends ShapeView {
    render(panel: Readonly<GNode>, context: RenderingContext): VNode | undefined {
        if (!this.isVisible(panel, context)) {
            return undefined;
        }
        return (
            <g class-variables={true}>
                <rect class-variables-panel={true} x={0} y={0} width={Math.max(0, panel.size.width)} height={Math.max(0, panel.size.height)} rx={6} />
                {context.renderChildren(panel)}
            </g>
        );
    }
}
