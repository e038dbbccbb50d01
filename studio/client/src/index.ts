import 'reflect-metadata';

import {
    BaseJsonrpcGLSPClient,
    DiagramLoader,
    EditorContextService,
    GLSPActionDispatcher,
    GLSPClient,
    GLSPWebSocketProvider,
    SaveModelAction,
    SetViewportAction,
    STANDALONE_MODULE_CONFIG,
    createDiagramOptionsModule,
    initializeDiagramContainer
} from '@eclipse-glsp/client';
import '@eclipse-glsp/client/css/glsp-sprotty.css';
import { Container } from 'inversify';
import { MessageConnection } from 'vscode-jsonrpc';
import '../static/studio.css';
import { lanesDiagramModule } from './lanes-diagram-module';

const params = new URLSearchParams(window.location.search);
const token = params.get('token') ?? '';
const file = params.get('file');
const started = performance.now();

if (file) {
    openDiagram(file);
} else {
    listFiles();
}

/** A folder was opened: list its sequences, each a link to its diagram. */
async function listFiles(): Promise<void> {
    document.body.classList.add('file-list');
    const response = await fetch(`/api/files?token=${encodeURIComponent(token)}`);
    const list = document.getElementById('files')!;
    if (!response.ok) {
        list.textContent = 'This studio session needs the token of its URL; open the URL robolanes studio printed.';
        return;
    }
    const workspace = (await response.json()) as { root: string; files: string[] };
    document.getElementById('title')!.textContent = `Sequences in ${workspace.root}`;
    for (const name of workspace.files) {
        const link = document.createElement('a');
        link.href = `?token=${encodeURIComponent(token)}&file=${encodeURIComponent(name)}`;
        link.textContent = name;
        const item = document.createElement('li');
        item.append(link);
        list.append(item);
    }
}

function openDiagram(name: string): void {
    document.getElementById('title')!.textContent = name;
    document.title = `${name} – RoboLanes studio`;
    const protocol = window.location.protocol === 'https:' ? 'wss' : 'ws';
    const provider = new GLSPWebSocketProvider(`${protocol}://${window.location.host}/lanes?token=${encodeURIComponent(token)}`);
    let client: GLSPClient;
    const initialize = async (connection: MessageConnection, isReconnecting = false): Promise<void> => {
        client = new BaseJsonrpcGLSPClient({ id: 'robolanes-studio', connectionProvider: connection });
        const container = initializeDiagramContainer(
            new Container(),
            lanesDiagramModule,
            createDiagramOptionsModule({ clientId: 'sprotty', diagramType: 'lanes-diagram', glspClientProvider: async () => client, sourceUri: name }),
            STANDALONE_MODULE_CONFIG
        );
        // Kept for the end-to-end tests and the benchmark, which measure and drive the editor.
        const dispatcher = container.get(GLSPActionDispatcher);
        const model = (): unknown => container.get(EditorContextService).modelRoot;
        (window as unknown as { studio: object }).studio = { container, dispatcher, model, started };
        saveFromAnywhere(() => dispatcher.dispatch(SaveModelAction.create()));
        await container.get(DiagramLoader).load({ requestModelOptions: { isReconnecting } });
        // A margin around the diagram, so that markers on the top-left elements are not cut off.
        dispatcher.dispatch(SetViewportAction.create('lanes', { scroll: { x: -16, y: -16 }, zoom: 1 }, { animate: false }));
        (window as unknown as { studio: { loaded?: number } }).studio.loaded = performance.now();
    };
    provider.listen({
        onConnection: connection => initialize(connection),
        onReconnect: connection => {
            client.stop();
            initialize(connection, true);
        },
        logger: console
    });
}

/**
 * Ctrl+S saves wherever the focus is (the call form, the palette), not only in the diagram, whose
 * own key handler saves when it has the focus; the browser's "save page" never opens.
 */
function saveFromAnywhere(save: () => void): void {
    document.onkeydown = event => {
        if ((event.ctrlKey || event.metaKey) && event.key.toLowerCase() === 's') {
            event.preventDefault();
            if (!document.getElementById('sprotty')?.contains(event.target as Node)) {
                save();
            }
        }
    };
}
