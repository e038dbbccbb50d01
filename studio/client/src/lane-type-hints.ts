import { GModelElement, GModelElementSchema, ShapeTypeHint, TypeHintProvider } from '@eclipse-glsp/client';
import { injectable } from 'inversify';
import { LanesModelTypes, actionTypePrefix } from './lanes-model-types';

/**
 * Narrows what a lane accepts to the actions of its own resource: dragging MoveTo over the LeftArm
 * lane shows the not-allowed cursor and sends nothing. (The server refuses it too.)
 */
@injectable()
export class LaneTypeHintProvider extends TypeHintProvider {
    override getShapeTypeHint(input: GModelElement | GModelElementSchema | string): ShapeTypeHint | undefined {
        const hint = super.getShapeTypeHint(input);
        if (hint && typeof input !== 'string' && input.type === LanesModelTypes.LANE) {
            const resource = (input as { args?: Record<string, unknown> }).args?.['resource'];
            if (typeof resource === 'string') {
                return { ...hint, containableElementTypeIds: [actionTypePrefix(resource)] };
            }
        }
        return hint;
    }
}
