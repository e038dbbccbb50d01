import { Action, ICommand, ToolPalette } from '@eclipse-glsp/client';
import { injectable } from 'inversify';

/** What the server sends when a robot class the sequence uses changed on disk. */
export const ROBOT_CLASSES_CHANGED = 'robolanesRobotClassesChanged';

/**
 * The palette lists what the robot class offers, so it asks the server again when a robot class
 * changed on disk. (GLSP's palette does that by itself only for palettes with dynamic ghost
 * elements, and then after every update of the model.)
 */
@injectable()
export class LanesToolPalette extends ToolPalette {
    override handle(action: Action): ICommand | Action | void {
        if (action.kind === ROBOT_CLASSES_CHANGED) {
            this.askAgain();
            return;
        }
        return super.handle(action);
    }

    protected async askAgain(): Promise<void> {
        await this.setPaletteItems();
        this.paletteItemsCopy = [];
        this.requestFilterUpdate(this.searchField.value);
    }
}
