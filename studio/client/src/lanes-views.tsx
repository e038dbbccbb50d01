/** @jsx svg */
import { GEdge, GEdgeView, GNode, Point, RenderingContext, ShapeView, angleOfPoint, svg, toDegrees } from '@eclipse-glsp/client';
import { injectable } from 'inversify';
import { VNode } from 'snabbdom';

const HEADER_WIDTH = 130;

/** A dependency: a polyline with an arrow head where it enters the later action. */
@injectable()
export class DependencyEdgeView extends GEdgeView {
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
