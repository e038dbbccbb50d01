package org.robolanes.ui.outline;

import java.util.List;

import org.eclipse.core.resources.IFile;
import org.eclipse.jface.text.DocumentEvent;
import org.eclipse.jface.text.IDocument;
import org.eclipse.jface.text.IDocumentListener;
import org.eclipse.jface.viewers.ITreeContentProvider;
import org.eclipse.jface.viewers.IStructuredSelection;
import org.eclipse.jface.viewers.LabelProvider;
import org.eclipse.jface.viewers.SelectionChangedEvent;
import org.eclipse.lsp4j.DocumentSymbol;
import org.eclipse.swt.widgets.Composite;
import org.eclipse.swt.widgets.Display;
import org.eclipse.ui.texteditor.ITextEditor;
import org.eclipse.ui.views.contentoutline.ContentOutlinePage;
import org.eclipse.xtext.ide.server.symbol.HierarchicalDocumentSymbolService;
import org.eclipse.xtext.util.CancelIndicator;
import org.robolanes.ui.languages.ParsedText;

/**
 * The outline of a RoboLanes file: the document symbols of the IDE services (structs, resources and
 * actions of a robot class; variables and actions of a sequence), updated shortly after each change.
 * Selecting a symbol selects its name in the editor.
 */
final class RoboLanesOutlinePage extends ContentOutlinePage {

	private static final int UPDATE_DELAY_MS = 400;

	private final ITextEditor editor;
	private final IFile file;
	private final IDocument document;
	private final Runnable update = this::update;
	private final IDocumentListener listener = new IDocumentListener() {
		@Override
		public void documentAboutToBeChanged(DocumentEvent event) {
		}

		@Override
		public void documentChanged(DocumentEvent event) {
			Display.getCurrent().timerExec(UPDATE_DELAY_MS, update);
		}
	};

	RoboLanesOutlinePage(ITextEditor editor, IFile file) {
		this.editor = editor;
		this.file = file;
		this.document = editor.getDocumentProvider().getDocument(editor.getEditorInput());
	}

	@Override
	public void createControl(Composite parent) {
		super.createControl(parent);
		getTreeViewer().setContentProvider(new SymbolContent());
		getTreeViewer().setLabelProvider(new LabelProvider() {
			@Override
			public String getText(Object element) {
				DocumentSymbol symbol = (DocumentSymbol) element;
				return symbol.getDetail() == null || symbol.getDetail().isBlank() ? symbol.getName() : symbol.getName() + " : " + symbol.getDetail();
			}
		});
		document.addDocumentListener(listener);
		update();
	}

	private void update() {
		if (getTreeViewer() == null || getTreeViewer().getControl().isDisposed()) {
			return;
		}
		ParsedText parsed = ParsedText.of(file, document.get());
		List<DocumentSymbol> symbols = parsed == null ? List.of()
				: parsed.service(HierarchicalDocumentSymbolService.class).getSymbols(parsed.resource(), CancelIndicator.NullImpl);
		getTreeViewer().setInput(symbols);
		getTreeViewer().expandAll();
	}

	@Override
	public void selectionChanged(SelectionChangedEvent event) {
		super.selectionChanged(event);
		if (((IStructuredSelection) event.getSelection()).getFirstElement() instanceof DocumentSymbol symbol) {
			ParsedText parsed = ParsedText.of(file, document.get());
			int start = parsed.document().getOffSet(symbol.getSelectionRange().getStart());
			int end = parsed.document().getOffSet(symbol.getSelectionRange().getEnd());
			editor.selectAndReveal(start, end - start);
		}
	}

	@Override
	public void dispose() {
		document.removeDocumentListener(listener);
		super.dispose();
	}

	private static final class SymbolContent implements ITreeContentProvider {
		@Override
		public Object[] getElements(Object input) {
			return ((List<?>) input).toArray();
		}

		@Override
		public Object[] getChildren(Object parent) {
			List<DocumentSymbol> children = ((DocumentSymbol) parent).getChildren();
			return children == null ? new Object[0] : children.toArray();
		}

		@Override
		public Object getParent(Object element) {
			return null;
		}

		@Override
		public boolean hasChildren(Object element) {
			return getChildren(element).length > 0;
		}
	}
}
