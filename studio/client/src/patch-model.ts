import {
    Action,
    CommandExecutionContext,
    CommandReturn,
    FeedbackAwareUpdateModelCommand,
    GChildElement,
    GModelElementSchema,
    GParentElement,
    TYPES,
    UpdateModelAction
} from '@eclipse-glsp/client';
import { inject, injectable, interfaces } from 'inversify';

/**
 * What changed in the diagram since the server last sent it (the server's DiagramPatch): elements
 * gone, elements whose own properties changed (without their children), and new elements with
 * their place. After an edit of a large sequence that is a few dozen elements, not thousands.
 */
export interface PatchModelAction extends Action {
    kind: typeof PatchModelAction.KIND;
    removed: string[];
    changed: GModelElementSchema[];
    added: { parentId: string; index: number; element: GModelElementSchema }[];
}

export namespace PatchModelAction {
    export const KIND = 'patchModel';
}

/**
 * Applies a patch to the diagram in place, then updates the view like a model update from the
 * server does (the feedback of tools kept, listeners told), without building the diagram anew.
 */
@injectable()
export class PatchModelCommand extends FeedbackAwareUpdateModelCommand {
    constructor(@inject(TYPES.Action) protected readonly patch: PatchModelAction) {
        super(UpdateModelAction.create({ type: 'graph', id: '' }, { animate: false }));
    }

    override execute(context: CommandExecutionContext): CommandReturn {
        const root = context.root;
        for (const id of this.patch.removed) {
            const element = root.index.getById(id);
            if (element instanceof GChildElement) {
                element.parent.remove(element);
            }
        }
        for (const schema of this.patch.changed) {
            this.replace(root.index.getById(schema.id), schema, context);
        }
        for (const { parentId, index, element } of this.patch.added) {
            const parent = root.index.getById(parentId);
            if (parent instanceof GParentElement) {
                parent.add(context.modelFactory.createElement(element), Math.min(index, parent.children.length));
            }
        }
        this.oldRoot = root;
        this.newRoot = root;
        return this.performUpdate(root, root, context);
    }

    /** A changed element is made anew from its properties (so that one no longer set is gone) and keeps its children. */
    protected replace(element: unknown, schema: GModelElementSchema, context: CommandExecutionContext): void {
        if (!(element instanceof GChildElement)) {
            return;
        }
        const parent = element.parent;
        const place = parent.children.indexOf(element);
        const fresh = context.modelFactory.createElement({ ...schema, children: [] });
        parent.remove(element);
        if (fresh instanceof GParentElement) {
            for (const child of element.children) {
                (fresh.children as GChildElement[]).push(child);
                (child as { parent: GParentElement }).parent = fresh;
            }
        }
        parent.add(fresh, place);
    }
}

/**
 * Registers the patch command for its action, as sprotty's configureCommand would; that one reads
 * the kind off the class, which the update command it extends fixes to 'updateModel'.
 */
export function configurePatchModelCommand(context: { bind: interfaces.Bind }): void {
    context.bind(TYPES.CommandRegistration).toDynamicValue(registration => ({
        kind: PatchModelAction.KIND,
        factory: (action: Action) => {
            const container = registration.container.createChild();
            container.bind(TYPES.Action).toConstantValue(action);
            container.bind(PatchModelCommand).toSelf();
            return container.get(PatchModelCommand);
        }
    }));
}
