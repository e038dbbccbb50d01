import {
    Action,
    GLSPActionDispatcher,
    GModelRoot,
    IActionHandler,
    ISelectionListener,
    Operation,
    RequestAction,
    ResponseAction
} from '@eclipse-glsp/client';
import { inject, injectable } from 'inversify';

/** The call form's messages: keep in step with ActionFormActions.java on the server. */
interface FormParameter { name: string; type: string; value: string; choices: string[]; literalAllowed: boolean }
interface FormResult { type?: string | null; variable: string; choices: string[] }
interface SetActionFormAction extends ResponseAction { kind: 'setActionForm'; actionId: string; title: string; parameters: FormParameter[]; result: FormResult }

/**
 * The side panel that edits the selected action's call: one row per parameter with the variables of
 * a fitting type to pick (or a literal to type, for primitive types), and the result binding.
 */
@injectable()
export class ActionForm implements ISelectionListener {
    @inject(GLSPActionDispatcher) protected dispatcher!: GLSPActionDispatcher;

    protected panel(): HTMLElement {
        return document.getElementById('action-form')!;
    }

    selectionChanged(_root: Readonly<GModelRoot>, selected: string[]): void {
        const actions = selected.filter(id => id.startsWith('action_'));
        if (actions.length !== 1) {
            this.panel().replaceChildren(hint('Select one action to edit its arguments and result.'));
            return;
        }
        const request = { kind: 'requestActionForm', actionId: actions[0], requestId: RequestAction.generateRequestId() };
        this.dispatcher.request(request as unknown as RequestAction<SetActionFormAction>).then(response => this.show(response as SetActionFormAction));
    }

    protected show(form: SetActionFormAction): void {
        const panel = this.panel();
        const title = document.createElement('h3');
        title.textContent = form.title;
        const rows = form.parameters.map(p => this.parameterRow(p));
        const result = this.resultRow(form.result);
        const apply = document.createElement('button');
        apply.id = 'action-form-apply';
        apply.textContent = 'Apply';
        apply.onclick = () => this.apply(form, rows.map(r => r.read), result.read);
        panel.replaceChildren(title, ...rows.map(r => r.element), result.element, apply);
    }

    protected parameterRow(parameter: FormParameter): { element: HTMLElement; read: () => [string, string] } {
        const row = labelled(`${parameter.name}: ${parameter.type}`);
        const select = choices(parameter.choices, parameter.value, parameter.literalAllowed ? 'a value…' : undefined);
        select.dataset['parameter'] = parameter.name;
        const literal = document.createElement('input');
        literal.placeholder = `${parameter.type} value`;
        literal.value = parameter.choices.includes(parameter.value) ? '' : parameter.value;
        literal.hidden = select.value !== '';
        literal.dataset['literal'] = parameter.name;
        select.onchange = () => (literal.hidden = select.value !== '');
        row.append(select, literal);
        return { element: row, read: () => [parameter.name, select.value !== '' ? select.value : literal.value] };
    }

    protected resultRow(result: FormResult): { element: HTMLElement; read: () => string } {
        if (result.type == null) {
            return { element: hint('This action returns nothing.'), read: () => '' };
        }
        const row = labelled(`result (${result.type}) ->`);
        const select = choices(result.choices, result.variable, '(not stored)');
        select.id = 'action-form-result';
        row.append(select);
        return { element: row, read: () => select.value };
    }

    protected apply(form: SetActionFormAction, parameters: (() => [string, string])[], result: () => string): void {
        const operation = {
            kind: 'editActionCall',
            isOperation: true,
            actionId: form.actionId,
            arguments: Object.fromEntries(parameters.map(read => read())),
            result: result()
        };
        this.dispatcher.dispatch(operation as unknown as Operation);
    }
}

function hint(text: string): HTMLElement {
    const paragraph = document.createElement('p');
    paragraph.className = 'form-hint';
    paragraph.textContent = text;
    return paragraph;
}

function labelled(text: string): HTMLElement {
    const row = document.createElement('label');
    row.className = 'form-row';
    row.append(Object.assign(document.createElement('span'), { textContent: text }));
    return row;
}

function choices(names: string[], current: string, empty: string | undefined): HTMLSelectElement {
    const select = document.createElement('select');
    if (empty !== undefined) {
        select.append(new Option(empty, ''));
    }
    names.forEach(name => select.append(new Option(name, name)));
    select.value = names.includes(current) ? current : '';
    return select;
}

/** Shows the server's messages (a file changed on disk, a save that kept a copy) above the diagram. */
@injectable()
export class MessageBanner implements IActionHandler {
    handle(action: Action): void {
        const message = action as Action & { message?: string; severity?: string };
        const banner = document.getElementById('messages');
        if (!banner || !message.message) {
            return;
        }
        const line = document.createElement('div');
        line.className = `message ${String(message.severity ?? 'INFO').toLowerCase()}`;
        line.textContent = message.message;
        banner.append(line);
        setTimeout(() => line.remove(), 15000);
    }
}
